#include "session_store.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include "memory_estimate.hpp"
#include "ralign/allocator.hpp"
#include "state_codec.hpp"

namespace ralign::server {

namespace {

// Sessions estimated at this or more give their memory back when destroyed.
constexpr long kTrimAfter = 32L << 20;

std::string mib(long bytes) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f MiB", bytes / 1048576.0);
  return s;
}

}  // namespace

std::string random_session_id() {
  std::random_device rd;
  std::string id;
  for (int i = 0; i < 4; ++i) {  // 4 x 32 bits
    char hex[9];
    std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(rd()));
    id += hex;
  }
  return id;
}

SessionStore::SessionStore(Limits limits, StateStore* db) : limits_(limits), db_(db) {}

SessionStore::~SessionStore() { stop_reaper(); }

void SessionStore::check_room(long num_nodes, long num_triangles) const {
  std::lock_guard<std::mutex> lock(mutex_);
  check_room_locked(num_nodes, estimate_session_bytes(num_nodes, num_triangles));
}

void SessionStore::check_file_room(long bytes) const {
  if (limits_.max_nodes > 0 && bytes > 256 * limits_.max_nodes) {
    throw LimitError("a mesh file of " + std::to_string(bytes) +
                     " bytes is larger than a mesh of --max-nodes " +
                     std::to_string(limits_.max_nodes) + " needs");
  }
  std::lock_guard<std::mutex> lock(mutex_);
  check_room_locked(0, bytes);
}

void SessionStore::check_room_locked(long num_nodes, long bytes) const {
  if (limits_.max_nodes > 0 && num_nodes > limits_.max_nodes) {
    throw LimitError("mesh has " + std::to_string(num_nodes) + " nodes, more than --max-nodes " +
                     std::to_string(limits_.max_nodes));
  }
  const int held = static_cast<int>(sessions_.size()) + sessions_reserved_;
  if (limits_.max_sessions > 0 && held >= limits_.max_sessions) {
    throw LimitError("the server holds " + std::to_string(held) +
                     " sessions, the --max-sessions limit");
  }
  const long own = server_base_bytes() + limits_.message_headroom_bytes;
  const long used = own + bytes_in_use_ + bytes_reserved_;
  if (limits_.max_memory_bytes > 0 && used + bytes > limits_.max_memory_bytes) {
    throw LimitError("a session on " + std::to_string(num_nodes) + " nodes needs about " +
                     mib(bytes) + "; the server uses about " + mib(used) + " (" +
                     std::to_string(sessions_.size()) + " sessions, and " + mib(own) +
                     " of its own and for a message in flight) of its --max-memory-mb " +
                     std::to_string(limits_.max_memory_bytes >> 20) + " MiB");
  }
}

std::shared_ptr<Session> SessionStore::own(std::unique_ptr<Session> session) const {
  const bool large = session->memory_estimate() >= kTrimAfter;
  return std::shared_ptr<Session>(session.release(), [large](Session* s) {
    delete s;
    if (large) release_free_memory();
  });
}

std::shared_ptr<Session> SessionStore::create(Mesh reference, AlignOptions options,
                                              std::string owner, std::string id) {
  const long nodes = reference.num_nodes();
  const long bytes =
      estimate_session_bytes(nodes, reference.num_triangles(), options.relax_reference);
  {  // Room is reserved while the Aligner is built outside the lock.
    std::lock_guard<std::mutex> lock(mutex_);
    if (!id.empty() && sessions_.count(id)) throw SessionExists("session '" + id + "' exists");
    check_room_locked(nodes, bytes);
    bytes_reserved_ += bytes;
    ++sessions_reserved_;
  }
  const auto unreserve = [&] {
    std::lock_guard<std::mutex> lock(mutex_);
    bytes_reserved_ -= bytes;
    --sessions_reserved_;
  };
  std::shared_ptr<Session> session;
  try {
    if (id.empty()) id = random_session_id();
    session = own(std::make_unique<Session>(std::move(id), std::move(owner), std::move(reference),
                                            options, db_, bytes));
    if (db_) db_->insert(session->id(), session->owner(), session->reference(), options, {});
  } catch (...) {
    unreserve();
    throw;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  bytes_reserved_ -= bytes;
  --sessions_reserved_;
  bytes_in_use_ += bytes;
  sessions_.emplace(session->id(), session);
  return session;
}

std::shared_ptr<Session> SessionStore::take_over(const std::string& id) {
  std::lock_guard<std::mutex> one_at_a_time(load_mutex_);
  {  // Another call may have loaded it meanwhile.
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = sessions_.find(id);
    if (it != sessions_.end()) return it->second;
  }
  std::optional<StoredSession> s;
  try {
    s = db_->take_over(id);
  } catch (const CodecError& e) {
    spdlog::error("session {} in {} cannot be read: {}", id, db_->where(), e.what());
    throw StorageError("session " + id + " cannot be read from the store: " + e.what());
  }
  if (!s) return nullptr;
  const long bytes = estimate_session_bytes(s->reference.num_nodes(), s->reference.num_triangles(),
                                            s->options.relax_reference);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    check_room_locked(s->reference.num_nodes(), bytes);
    bytes_reserved_ += bytes;
    ++sessions_reserved_;
  }
  std::shared_ptr<Session> session;
  try {
    session = own(std::make_unique<Session>(std::move(s->id), std::move(s->owner),
                                            std::move(s->reference), s->options, db_, bytes,
                                            RestoredState{s->marks, std::move(s->committed)}));
  } catch (...) {
    std::lock_guard<std::mutex> lock(mutex_);
    bytes_reserved_ -= bytes;
    --sessions_reserved_;
    db_->forget(id);
    throw;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  bytes_reserved_ -= bytes;
  --sessions_reserved_;
  bytes_in_use_ += bytes;
  sessions_.emplace(id, session);
  ++takeovers_;
  return session;
}

std::shared_ptr<Session> SessionStore::drop_locked(const std::string& id) {
  auto it = sessions_.find(id);
  if (it == sessions_.end()) return nullptr;
  std::shared_ptr<Session> gone = std::move(it->second);
  gone->mark_closed();
  bytes_in_use_ -= gone->memory_estimate();
  sessions_.erase(it);
  return gone;
}

std::shared_ptr<Session> SessionStore::acquire(const std::string& id, bool confirm) {
  if (!db_ || !db_->shared()) return get(id);
  std::shared_ptr<Session> held;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = sessions_.find(id);
    if (it != sessions_.end()) held = it->second;
  }
  if (held && (!confirm || db_->confirm(id))) {
    held->touch();
    return held;
  }
  if (held) {  // another replica took it: this copy is stale
    spdlog::info("session {}: taken over by another replica; loading it again", id);
    std::lock_guard<std::mutex> lock(mutex_);
    if (sessions_.count(id) && sessions_[id] == held) drop_locked(id);
    db_->forget(id);
  }
  held.reset();  // destroyed outside the lock
  auto session = take_over(id);
  if (!session) throw SessionNotFound("no session '" + id + "'");
  session->touch();
  return session;
}

bool SessionStore::still_held(const Session& session) {
  if (!db_ || !db_->shared()) return true;
  return db_->confirm(session.id());
}

void SessionStore::let_go(const Session& session) {
  if (!db_ || !db_->shared()) return;
  std::shared_ptr<Session> gone;  // destroyed outside the lock
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = sessions_.find(session.id());
    if (it == sessions_.end() || it->second.get() != &session) return;
    gone = drop_locked(session.id());
  }
  db_->forget(session.id());
  spdlog::info("session {}: let go, another replica holds it", session.id());
}

bool SessionStore::confirm_or_let_go(const Session& session) {
  if (still_held(session)) return true;
  let_go(session);
  return false;
}

void SessionStore::held_after(Session& session, const WindowState& before) {
  if (!db_ || !db_->shared()) return;
  const WindowState after = session.marks();
  const bool wrote = after.window != before.window || after.closed != before.closed ||
                     after.committed_window != before.committed_window ||
                     after.commit != before.commit;
  if (wrote || db_->confirm(session.id())) return;
  let_go(session);
  throw LeaseLost("session " + session.id() +
                  " was taken over by another replica during the step; nothing of it was kept");
}

int SessionStore::sweep_leases() {
  if (!db_ || !db_->shared()) return 0;
  const auto now = std::chrono::steady_clock::now();
  std::vector<std::string> held, used;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [id, s] : sessions_) {
      held.push_back(id);
      if (s->last_used() >= last_sweep_) used.push_back(id);
    }
  }
  last_sweep_ = now;
  std::vector<std::shared_ptr<Session>> gone;
  {
    const std::vector<std::string> lost = db_->lost(held);
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& id : lost) {
      if (auto s = drop_locked(id)) gone.push_back(std::move(s));
      db_->forget(id);
    }
  }
  for (const auto& s : gone) spdlog::info("session {}: let go, another replica holds it", s->id());
  const double orphan_after = static_cast<double>(limits_.idle_timeout.count());
  for (const auto& id : db_->renew(used, orphan_after)) {
    spdlog::info("session {} deleted from {}: no replica used it for {} s", id, db_->where(),
                 limits_.idle_timeout.count());
  }
  return static_cast<int>(gone.size());
}

int SessionStore::restore() {
  if (!db_ || db_->shared()) return 0;
  int restored = 0;
  db_->for_each(
      [&](StoredSession&& s) {
        const long bytes = estimate_session_bytes(
            s.reference.num_nodes(), s.reference.num_triangles(), s.options.relax_reference);
        const std::string id = s.id;
        try {
          auto session = own(std::make_unique<Session>(
              std::move(s.id), std::move(s.owner), std::move(s.reference), s.options, db_, bytes,
              RestoredState{s.marks, std::move(s.committed)}));
          std::lock_guard<std::mutex> lock(mutex_);
          bytes_in_use_ += bytes;
          sessions_.emplace(id, std::move(session));
          ++restored;
        } catch (const std::exception& e) {
          spdlog::error("session {} in {} cannot be restored, left stored: {}", id, db_->where(),
                        e.what());
        }
      },
      [&](const std::string& id, const std::string& why) {
        spdlog::error("session {} in {} cannot be read, left stored: {}", id, db_->where(), why);
      });
  const long used = server_base_bytes() + limits_.message_headroom_bytes + bytes_in_use_;
  if (limits_.max_memory_bytes > 0 && used > limits_.max_memory_bytes) {
    spdlog::warn(
        "the restored sessions need about {} with the server, more than --max-memory-mb {}",
        mib(used), limits_.max_memory_bytes >> 20);
  }
  return restored;
}

std::shared_ptr<Session> SessionStore::get(const std::string& id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = sessions_.find(id);
  if (it == sessions_.end()) throw SessionNotFound("no session '" + id + "'");
  it->second->touch();
  return it->second;
}

void SessionStore::close(const std::string& id) {
  get(id);                        // SessionNotFound
  if (db_) db_->remove(id);       // first: a session that cannot be deleted stays open
  std::shared_ptr<Session> gone;  // destroyed (and its memory released) outside the lock
  std::lock_guard<std::mutex> lock(mutex_);
  gone = drop_locked(id);
  if (!gone) throw SessionNotFound("no session '" + id + "'");
  if (db_) db_->forget(id);
}

void SessionStore::forget(const std::string& id) {
  try {
    if (db_) db_->remove(id);
  } catch (const std::exception& e) {
    spdlog::error("session {}: {}", id, e.what());
  }
}

std::size_t SessionStore::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sessions_.size();
}

long SessionStore::memory_in_use() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return bytes_in_use_;
}

int SessionStore::reap_idle() {
  if (limits_.idle_timeout.count() <= 0) return 0;
  const auto cutoff = std::chrono::steady_clock::now() - limits_.idle_timeout;
  std::vector<std::shared_ptr<Session>> reaped;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = sessions_.begin(); it != sessions_.end();) {
      const Session& s = *it->second;
      if (!s.streaming() && s.last_used() < cutoff) {
        it->second->mark_closed();
        bytes_in_use_ -= s.memory_estimate();
        reaped.push_back(std::move(it->second));
        it = sessions_.erase(it);
      } else {
        ++it;
      }
    }
  }
  for (const auto& s : reaped) {
    forget(s->id());
    spdlog::info("session {} closed after {} s idle", s->id(), limits_.idle_timeout.count());
  }
  return static_cast<int>(reaped.size());
}

int SessionStore::end_silent_streams() {
  if (limits_.stream_timeout.count() <= 0) return 0;
  const auto cutoff = std::chrono::steady_clock::now() - limits_.stream_timeout;
  std::vector<std::shared_ptr<Session>> streaming;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [id, s] : sessions_)
      if (s->streaming()) streaming.push_back(s);
  }
  int ended = 0;
  for (const auto& s : streaming) {
    if (!s->cancel_silent_stream(cutoff)) continue;
    ++ended;
    spdlog::info("session {}: Track stream ended, no frame for {} s", s->id(),
                 limits_.stream_timeout.count());
  }
  return ended;
}

void SessionStore::start_reaper() {
  const auto shortest = [&] {
    std::chrono::seconds t = limits_.idle_timeout;
    if (t.count() <= 0 || (limits_.stream_timeout.count() > 0 && limits_.stream_timeout < t))
      t = limits_.stream_timeout;
    return t;
  }();
  const bool shared = db_ && db_->shared();  // the lease sweep runs whatever the timeouts
  if ((shortest.count() <= 0 && !shared) || reaper_.joinable()) return;
  // Look a few times a timeout, at least once a second.
  const auto period = shortest.count() <= 0
                          ? std::chrono::milliseconds(1000)
                          : std::clamp<std::chrono::milliseconds>(
                                std::chrono::duration_cast<std::chrono::milliseconds>(shortest) / 4,
                                std::chrono::milliseconds(50), std::chrono::milliseconds(1000));
  reaper_ = std::thread([this, period] {
    std::unique_lock<std::mutex> lock(reaper_mutex_);
    while (!reaper_wake_.wait_for(lock, period, [this] { return reaper_stop_; })) {
      lock.unlock();
      end_silent_streams();
      reap_idle();
      try {
        sweep_leases();
      } catch (const std::exception& e) {
        spdlog::warn("lease sweep: {}", e.what());
      }
      lock.lock();
    }
  });
}

void SessionStore::stop_reaper() {
  {
    std::lock_guard<std::mutex> lock(reaper_mutex_);
    reaper_stop_ = true;
  }
  reaper_wake_.notify_all();
  if (reaper_.joinable()) reaper_.join();
}

}  // namespace ralign::server
