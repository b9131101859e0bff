// Where ralign-server keeps its sessions: the interface both stores
// implement, SQLite in --state-dir (session_db.hpp, one server a directory)
// and PostgreSQL at --state-url (pg_store.hpp, shared by every replica).
// Both store the same records (state_codec.hpp) at the same moments
// (session_db.hpp's table) with the same guarantee: every write is a
// committed transaction before the call returns, so a crash loses at most
// the open window's pending iteration, which is never written.
//
// A shared store adds ownership: one replica serves a session at a time.
// It holds the session's lease, an epoch in the session's row; a replica
// that receives a call for a session it does not hold takes the lease over
// (epoch + 1) and loads the session, and every write of the replica that
// held it before is refused from then on (fencing: LeaseLost), so two
// replicas can never both commit one session.
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ralign/alignment_state.hpp"
#include "ralign/mesh.hpp"
#include "ralign/options.hpp"
#include "window_state.hpp"

namespace ralign::server {

// The store cannot be opened, read or written; the message names the store
// and its reason.
struct StorageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The store cannot be reached now (the database is down or restarting):
// nothing was written; the call may be retried (UNAVAILABLE).
struct StoreUnavailable : StorageError {
  using StorageError::StorageError;
};

// Another replica took the session's lease over: this replica's write was
// refused and nothing changed (UNAVAILABLE: a retry reaches the replica that
// serves the session, or takes the session back here).
struct LeaseLost : StorageError {
  using StorageError::StorageError;
};

// CreateSession named an id that a session already has (ALREADY_EXISTS).
struct SessionExists : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A session as read back.
struct StoredSession {
  std::string id;
  std::string owner;
  Mesh reference;
  AlignOptions options;
  WindowState marks;
  std::optional<AlignmentState> committed;  // none: the reference state
};

class StateStore {
 public:
  virtual ~StateStore() = default;

  // The store for logs and errors: a file, or a database without its password.
  virtual const std::string& where() const = 0;
  // Replicas share it: sessions are loaded when first called (take_over),
  // not all at start (for_each).
  virtual bool shared() const = 0;

  // A new session, held by this replica. SessionExists when the id is taken.
  virtual void insert(const std::string& id, const std::string& owner, const Mesh& reference,
                      const AlignOptions& options, const WindowState& marks) = 0;
  // C changed: `committed` (nullptr: the reference state) and the marks.
  // `changes`, when given, lead in order from the C the store holds now (the
  // last one saved or loaded, commit number `stored_commit`) to `committed`:
  // C is then stored as their change (commit_record.hpp). A session closed
  // meanwhile is left closed.
  virtual void save_commit(const std::string& id, const WindowState& marks,
                           const AlignmentState* committed,
                           const std::vector<const StateChange*>& changes = {},
                           long stored_commit = -1) = 0;
  // The marks alone.
  virtual void save_window(const std::string& id, const WindowState& marks) = 0;
  virtual void remove(const std::string& id) = 0;

  // Every stored session, oldest first, one at a time (a store of one
  // server restores them all before it listens; a shared store has none to
  // give). A record that cannot be decoded is passed to `skipped` with the
  // reason and left in place.
  virtual void for_each(
      const std::function<void(StoredSession&&)>& restore,
      const std::function<void(const std::string& id, const std::string& why)>& skipped) = 0;

  // Shared stores. take_over: the session `id` with its lease taken by this
  // replica (none: no such session). CodecError for a record that cannot be
  // read. confirm: this replica still holds the lease it took. lost: those
  // of `held` whose lease another replica took, or that are gone. renew:
  // marks `used` as used now, for the idle reaping of orphans (sessions no
  // replica calls any more); returns the ids of orphans not renewed for
  // `orphan_after_s` seconds, which it deletes (0: none). forget: the
  // replica's bookkeeping of a session it let go.
  virtual std::optional<StoredSession> take_over(const std::string& id) {
    (void)id;
    return std::nullopt;
  }
  virtual bool confirm(const std::string& id) {
    (void)id;
    return true;
  }
  virtual std::vector<std::string> lost(const std::vector<std::string>& held) {
    (void)held;
    return {};
  }
  virtual std::vector<std::string> renew(const std::vector<std::string>& used,
                                         double orphan_after_s) {
    (void)used;
    (void)orphan_after_s;
    return {};
  }
  virtual void forget(const std::string& id) { (void)id; }
};

}  // namespace ralign::server
