// The server's sessions by id, their limits (count, nodes, memory), the
// store behind them (state_store.hpp), and the reaper that closes sessions
// left idle and ends Track streams left silent.
//
// With a shared store the sessions held here are those whose lease this
// replica holds: acquire() takes over a session another replica held (or
// one that no replica holds, after a restart), and the reaper lets go of
// sessions whose lease another replica took.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <unordered_map>

#include "session.hpp"
#include "state_store.hpp"

namespace ralign::server {

// A server limit was reached (RESOURCE_EXHAUSTED).
struct LimitError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// No session with that id (NOT_FOUND).
struct SessionNotFound : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Limits {
  int max_sessions = 64;                      // 0 = unlimited
  long max_nodes = 5'000'000;                 // per mesh; 0 = unlimited
  long max_memory_bytes = 0;                  // all sessions and the server; 0 = unlimited
  long message_headroom_bytes = 0;            // a message in flight, counted with the server
  std::chrono::seconds idle_timeout{3600};    // 0 = never
  std::chrono::seconds stream_timeout{3600};  // a Track stream without a frame; 0 = never
};

// 128 bits from std::random_device as 32 hex digits.
std::string random_session_id();

class SessionStore {
 public:
  // `db` may be null: sessions live in memory only.
  SessionStore(Limits limits, StateStore* db = nullptr);
  ~SessionStore();  // stops the reaper
  SessionStore(const SessionStore&) = delete;
  SessionStore& operator=(const SessionStore&) = delete;

  const Limits& limits() const { return limits_; }
  // Throws LimitError, giving the numbers, when a session on a mesh of this
  // size would pass a limit. Cheap: callers check before building anything,
  // and again as an upload grows.
  void check_room(long num_nodes, long num_triangles) const;
  // The same for a mesh file of `bytes` not yet parsed: it must fit in the
  // memory left, and hold no more than a mesh of --max-nodes needs (256
  // bytes a node, more than any text format takes).
  void check_file_room(long bytes) const;
  // Builds the session's Aligner (MeshError for a mesh the core refuses),
  // stores it in the database, then makes it visible.
  // `id` empty: a new random one; else the caller's (SessionExists when a
  // session has it).
  std::shared_ptr<Session> create(Mesh reference, AlignOptions options, std::string owner = {},
                                  std::string id = {});
  // Every session of the database, before the server listens. Returns how
  // many were restored; those that cannot be are logged and left stored.
  int restore();
  // Throws SessionNotFound.
  std::shared_ptr<Session> get(const std::string& id) const;
  // The session for a call: get(), and with a shared store the lease
  // confirmed, or taken over when another replica holds it or none does
  // (loaded from the store; LimitError when it does not fit). Throws
  // SessionNotFound, StoreUnavailable.
  // `confirm` false: a session held here is returned unconfirmed, for a
  // step that confirms afterwards (a step that writes is confirmed by its
  // fenced write; held_after() checks the others).
  std::shared_ptr<Session> acquire(const std::string& id, bool confirm = true);
  // With a shared store: false once another replica took the session.
  bool still_held(const Session& session);
  // After a step that started from marks `before`: the session's lease held
  // through it. A step that changed the marks wrote them, fenced, so it did;
  // one that wrote nothing is confirmed now. When another replica took the
  // session, this copy is let go and LeaseLost thrown (nothing of the step
  // is kept: only this replica's memory had it).
  void held_after(Session& session, const WindowState& before);
  // Drops this copy of a session whose lease another replica took (a write
  // of it failed with LeaseLost): the next call loads it again.
  void let_go(const Session& session);
  // still_held(), and let_go() when not.
  bool confirm_or_let_go(const Session& session);
  // Sessions taken over from the store since the start.
  long takeovers() const { return takeovers_.load(); }
  // Throws SessionNotFound.
  void close(const std::string& id);
  std::size_t size() const;
  // The estimated bytes of the sessions held (memory_estimate.hpp).
  long memory_in_use() const;

  // Closes sessions unused for limits().idle_timeout and ends streams silent
  // for limits().stream_timeout (no-op when both are 0).
  void start_reaper();
  void stop_reaper();
  int reap_idle();
  int end_silent_streams();
  // Shared store: lets go of the sessions another replica took, renews the
  // use of those used here, and deletes orphans (sessions no replica has
  // used for the idle timeout). Returns how many were let go.
  int sweep_leases();

 private:
  // The session's shared pointer: its memory goes back to the system when a
  // large one is destroyed.
  std::shared_ptr<Session> own(std::unique_ptr<Session> session) const;
  // Under mutex_: LimitError when one more session of `bytes` does not fit.
  void check_room_locked(long num_nodes, long bytes) const;
  void forget(const std::string& id);  // from the database, quietly
  // Loads `id` from a shared store with its lease; none when not stored.
  std::shared_ptr<Session> take_over(const std::string& id);
  // Out of the map (closed for whoever still holds it): under mutex_.
  std::shared_ptr<Session> drop_locked(const std::string& id);

  const Limits limits_;
  StateStore* const db_;
  mutable std::mutex mutex_;
  std::unordered_map<std::string, std::shared_ptr<Session>> sessions_;
  long bytes_in_use_ = 0;    // estimates of sessions_
  long bytes_reserved_ = 0;  // sessions being built
  int sessions_reserved_ = 0;
  std::mutex load_mutex_;  // one take-over at a time: two calls never load one session twice
  std::atomic<long> takeovers_{0};
  std::chrono::steady_clock::time_point last_sweep_ = std::chrono::steady_clock::now();

  std::mutex reaper_mutex_;
  std::condition_variable reaper_wake_;
  bool reaper_stop_ = false;
  std::thread reaper_;
};

}  // namespace ralign::server
