// The sessions of every replica in one PostgreSQL database
// (ralign-server --state-url postgresql://...): the tables of
// session_db.hpp, with the same records (state_codec.hpp), written at the
// same moments, each one statement committed before the call returns
// (durability: the constructor), and the same change encoding
// (commit_record.hpp).
//
// Ownership (state_store.hpp): each session's row holds `holder`, the
// replica that serves it, and `epoch`, its fencing token. A replica that
// inserts or takes over a session sets holder to itself and raises the
// epoch in one statement, under the row's lock, then reads the mesh and the
// state in the same transaction. Every later write of that replica is one
// statement led by an UPDATE ... WHERE epoch = the epoch it took, whose
// other parts (a state change, a state) act only on the row it updated:
// once another replica took the session, it touches no row, and the write
// fails (LeaseLost) with nothing changed. There is no time in the lease: a replica serves a
// session until another takes it; the proxy's consistent hash decides who
// that is. `used_unix` is renewed by the replica that serves the session
// (once a sweep for the sessions used since), so that sessions no replica
// calls any more are found and deleted after the idle timeout.
//
// Thread-safe: a pool of connections, one a unit of work.
#pragma once

#include <mutex>
#include <string>
#include <unordered_map>

#include "commit_record.hpp"
#include "pg_connection.hpp"
#include "state_store.hpp"

namespace ralign::server {

class PgStore final : public StateStore {
 public:
  // Connects, and creates the tables when missing (one replica at a time,
  // under an advisory lock). `replica` names this replica in the rows it
  // holds. `sync_every_commit` (--state-sync full): PostgreSQL's
  // synchronous_commit on, a commit flushed to its disk before the call
  // returns; off, a commit is in its WAL, which a kill of this server or a
  // restart of PostgreSQL keeps, and a crash of PostgreSQL's host may lose
  // (its last 0.6 s at most), as SQLite's normal is to a power loss.
  // Throws StoreUnavailable or StorageError.
  PgStore(const std::string& url, std::string replica, bool sync_every_commit = false,
          int connections = 4);

  const std::string& where() const override { return where_; }
  bool shared() const override { return true; }
  const std::string& replica() const { return replica_; }

  void insert(const std::string& id, const std::string& owner, const Mesh& reference,
              const AlignOptions& options, const WindowState& marks) override;
  void save_commit(const std::string& id, const WindowState& marks, const AlignmentState* committed,
                   const std::vector<const StateChange*>& changes = {},
                   long stored_commit = -1) override;
  void save_window(const std::string& id, const WindowState& marks) override;
  void remove(const std::string& id) override;
  void for_each(
      const std::function<void(StoredSession&&)>& restore,
      const std::function<void(const std::string& id, const std::string& why)>& skipped) override;

  std::optional<StoredSession> take_over(const std::string& id) override;
  bool confirm(const std::string& id) override;
  std::vector<std::string> lost(const std::vector<std::string>& held) override;
  std::vector<std::string> renew(const std::vector<std::string>& used,
                                 double orphan_after_s) override;
  void forget(const std::string& id) override;

  // The epoch this replica holds the session at (0: none); for tests.
  long epoch_of(const std::string& id);

 private:
  struct Held {
    long epoch = 0;
    StoredRecord record;
  };
  // One statement that writes the marks only while the lease is ours (and
  // more, in its CTEs) and selects how many sessions it updated: true when
  // it did, false when the session is gone (closed), LeaseLost when
  // another replica took it.
  bool fenced(pg::Connection& c, const std::string& id, long epoch, const std::string& sql,
              const pg::Params& params);
  Held held(const std::string& id);

  const std::string where_;
  const std::string replica_;
  pg::Pool pool_;
  std::mutex mutex_;
  std::unordered_map<std::string, Held> held_;  // by session id, under mutex_
};

}  // namespace ralign::server
