// The server's sessions by id, their limits, and the reaper that closes
// sessions left idle.
#pragma once

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <unordered_map>

#include "session.hpp"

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
  int max_sessions = 64;                    // 0 = unlimited
  long max_nodes = 5'000'000;               // per mesh; 0 = unlimited
  std::chrono::seconds idle_timeout{3600};  // 0 = never
};

// 128 bits from std::random_device as 32 hex digits.
std::string random_session_id();

class SessionStore {
 public:
  explicit SessionStore(Limits limits);
  ~SessionStore();  // stops the reaper
  SessionStore(const SessionStore&) = delete;
  SessionStore& operator=(const SessionStore&) = delete;

  const Limits& limits() const { return limits_; }
  // Throws LimitError before building anything when a limit is reached.
  void check_room(long num_nodes) const;
  // Builds the session's Aligner (MeshError for a mesh the core refuses).
  std::shared_ptr<Session> create(Mesh reference, AlignOptions options);
  // Throws SessionNotFound.
  std::shared_ptr<Session> get(const std::string& id) const;
  // Throws SessionNotFound.
  void close(const std::string& id);
  std::size_t size() const;

  // Closes sessions unused for limits().idle_timeout (no-op when 0).
  void start_reaper();
  void stop_reaper();
  int reap_idle();

 private:
  const Limits limits_;
  mutable std::mutex mutex_;
  std::unordered_map<std::string, std::shared_ptr<Session>> sessions_;

  std::mutex reaper_mutex_;
  std::condition_variable reaper_wake_;
  bool reaper_stop_ = false;
  std::thread reaper_;
};

}  // namespace ralign::server
