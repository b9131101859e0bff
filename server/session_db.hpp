// The sessions of ralign-server on disk: one SQLite database in WAL mode,
// DIR/sessions.sqlite3. A session has a row of small values in `sessions`
// (owner, options, window marks) and its large ones in tables of their
// own, `meshes`, `states` and `state_changes`: SQLite rewrites a whole row
// on every update, and the marks change every step.
//
//   created    id, owner (a hash of the caller's token, never the token),
//              the reference mesh and the options (state_codec.hpp)
//   committed  the committed state C and the window marks, every time C
//              changes (a window closes with a pending iteration, a
//              converged iteration, a reset): one transaction, so a crash
//              leaves the previous C or the new one, never a mix. C is
//              stored whole, or, when the caller says what the database
//              holds, as the change from it (state_codec.hpp: the nodes
//              that moved), a row of state_changes; C is then the stored
//              state with its changes applied in order. Once
//              the changes add up to half the state's size, the next
//              commit stores C whole again and drops them, so a session
//              of a million triangles whose curve moves writes what moved,
//              not the mesh, and a restore reads at most 1.5 states
//   window     the window marks alone when W moves without a commit
//   closed     the session's rows are deleted
//
// The pending iteration P is never written: a crash loses at most P. Each
// write is a committed transaction before the call returns (commits and
// marks of several sessions may share one: group_commit.hpp); in WAL mode
// with synchronous=NORMAL that survives the process being killed (kill -9,
// the OOM killer), and with synchronous=FULL (`sync_every_commit`) also
// the machine losing power.
//
// One server a directory: the constructor takes an exclusive lock on
// DIR/lock (flock, released when the process ends, however it ends) and
// refuses a directory another server holds. Thread-safe (one connection
// behind a mutex).
#pragma once

#include <functional>
#include <mutex>
#include <string>
#include <unordered_map>

#include "commit_record.hpp"
#include "group_commit.hpp"
#include "state_store.hpp"

struct sqlite3;

namespace ralign::server {

// Errors are StorageError, naming the file and SQLite's reason.
class SessionDb final : public StateStore {
 public:
  // Creates DIR (mode 0700) and the database when missing. Throws
  // StorageError.
  SessionDb(const std::string& dir, bool sync_every_commit = false);
  ~SessionDb();
  SessionDb(const SessionDb&) = delete;
  SessionDb& operator=(const SessionDb&) = delete;

  const std::string& path() const { return path_; }
  const std::string& where() const override { return path_; }
  bool shared() const override { return false; }

  void insert(const std::string& id, const std::string& owner, const Mesh& reference,
              const AlignOptions& options, const WindowState& marks) override;
  // C is stored as the change `changes` make from the stored C unless the
  // database's last commit has another number (a caller that lost track
  // gets C stored whole).
  void save_commit(const std::string& id, const WindowState& marks, const AlignmentState* committed,
                   const std::vector<const StateChange*>& changes = {},
                   long stored_commit = -1) override;
  void save_window(const std::string& id, const WindowState& marks) override;
  void remove(const std::string& id) override;
  void for_each(
      const std::function<void(StoredSession&&)>& restore,
      const std::function<void(const std::string& id, const std::string& why)>& skipped) override;
  long count();

 private:
  class Transaction;

  void exec(const char* sql);
  // Under mutex_, in a transaction (group_'s): false when the row is gone (closed).
  bool update_marks(const std::string& id, const WindowState& marks);
  bool save_change(const std::string& id, const WindowState& marks, const std::string& change);
  bool save_whole(const std::string& id, const WindowState& marks, const std::string* state);

  std::string dir_, path_;
  int lock_fd_ = -1;
  sqlite3* db_ = nullptr;
  std::mutex mutex_;
  std::unordered_map<std::string, StoredRecord> stored_;  // by session id, under mutex_
  GroupCommit group_;  // commits and window marks, many sessions a transaction
};

}  // namespace ralign::server
