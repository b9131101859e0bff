#include "session_store.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

namespace ralign::server {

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

SessionStore::SessionStore(Limits limits) : limits_(limits) {}

SessionStore::~SessionStore() { stop_reaper(); }

void SessionStore::check_room(long num_nodes) const {
  if (limits_.max_nodes > 0 && num_nodes > limits_.max_nodes) {
    throw LimitError("mesh has " + std::to_string(num_nodes) + " nodes, more than --max-nodes " +
                     std::to_string(limits_.max_nodes));
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (limits_.max_sessions > 0 && static_cast<int>(sessions_.size()) >= limits_.max_sessions) {
    throw LimitError("the server holds " + std::to_string(sessions_.size()) +
                     " sessions, the --max-sessions limit");
  }
}

std::shared_ptr<Session> SessionStore::create(Mesh reference, AlignOptions options) {
  check_room(reference.num_nodes());
  // The Aligner builds its topology outside the store's lock.
  auto session = std::make_shared<Session>(random_session_id(), std::move(reference), options);
  std::lock_guard<std::mutex> lock(mutex_);
  if (limits_.max_sessions > 0 && static_cast<int>(sessions_.size()) >= limits_.max_sessions) {
    throw LimitError("the server holds " + std::to_string(sessions_.size()) +
                     " sessions, the --max-sessions limit");
  }
  sessions_.emplace(session->id(), session);
  return session;
}

std::shared_ptr<Session> SessionStore::get(const std::string& id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = sessions_.find(id);
  if (it == sessions_.end()) throw SessionNotFound("no session '" + id + "'");
  it->second->touch();
  return it->second;
}

void SessionStore::close(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = sessions_.find(id);
  if (it == sessions_.end()) throw SessionNotFound("no session '" + id + "'");
  it->second->mark_closed();
  sessions_.erase(it);
}

std::size_t SessionStore::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sessions_.size();
}

int SessionStore::reap_idle() {
  if (limits_.idle_timeout.count() <= 0) return 0;
  const auto cutoff = std::chrono::steady_clock::now() - limits_.idle_timeout;
  std::vector<std::string> reaped;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = sessions_.begin(); it != sessions_.end();) {
      const Session& s = *it->second;
      if (!s.streaming() && s.last_used() < cutoff) {
        it->second->mark_closed();
        reaped.push_back(it->first);
        it = sessions_.erase(it);
      } else {
        ++it;
      }
    }
  }
  for (const auto& id : reaped) {
    spdlog::info("session {} closed after {} s idle", id, limits_.idle_timeout.count());
  }
  return static_cast<int>(reaped.size());
}

void SessionStore::start_reaper() {
  if (limits_.idle_timeout.count() <= 0 || reaper_.joinable()) return;
  // Look a few times a timeout, at least once a second.
  const auto period = std::clamp<std::chrono::milliseconds>(
      std::chrono::duration_cast<std::chrono::milliseconds>(limits_.idle_timeout) / 4,
      std::chrono::milliseconds(50), std::chrono::milliseconds(1000));
  reaper_ = std::thread([this, period] {
    std::unique_lock<std::mutex> lock(reaper_mutex_);
    while (!reaper_wake_.wait_for(lock, period, [this] { return reaper_stop_; })) {
      lock.unlock();
      reap_idle();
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
