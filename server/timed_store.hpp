// A StateStore that times every call of the store it wraps into Metrics
// (ralign_store_seconds{op=...}) and counts refused writes as lost leases:
// both stores are measured the same way without knowing of metrics.
#pragma once

#include <chrono>

#include "metrics.hpp"
#include "state_store.hpp"

namespace ralign::server {

class TimedStore final : public StateStore {
 public:
  TimedStore(StateStore& inner, Metrics& metrics) : inner_(inner), metrics_(metrics) {}

  const std::string& where() const override { return inner_.where(); }
  bool shared() const override { return inner_.shared(); }
  void insert(const std::string& id, const std::string& owner, const Mesh& reference,
              const AlignOptions& options, const WindowState& marks) override {
    timed(StoreOp::Insert, [&] { inner_.insert(id, owner, reference, options, marks); });
  }
  void save_commit(const std::string& id, const WindowState& marks, const AlignmentState* committed,
                   const std::vector<const StateChange*>& changes, long stored_commit) override {
    timed(StoreOp::Commit,
          [&] { inner_.save_commit(id, marks, committed, changes, stored_commit); });
  }
  void save_window(const std::string& id, const WindowState& marks) override {
    timed(StoreOp::Window, [&] { inner_.save_window(id, marks); });
  }
  void remove(const std::string& id) override {
    timed(StoreOp::Remove, [&] { inner_.remove(id); });
  }
  void for_each(
      const std::function<void(StoredSession&&)>& restore,
      const std::function<void(const std::string& id, const std::string& why)>& skipped) override {
    inner_.for_each(restore, skipped);
  }
  std::optional<StoredSession> take_over(const std::string& id) override {
    std::optional<StoredSession> s;
    timed(StoreOp::Load, [&] { s = inner_.take_over(id); });
    return s;
  }
  bool confirm(const std::string& id) override {
    bool held = false;
    timed(StoreOp::Confirm, [&] { held = inner_.confirm(id); });
    return held;
  }
  std::vector<std::string> lost(const std::vector<std::string>& held) override {
    std::vector<std::string> out;
    timed(StoreOp::Sweep, [&] { out = inner_.lost(held); });
    return out;
  }
  std::vector<std::string> renew(const std::vector<std::string>& used,
                                 double orphan_after_s) override {
    std::vector<std::string> out;
    timed(StoreOp::Sweep, [&] { out = inner_.renew(used, orphan_after_s); });
    return out;
  }
  void forget(const std::string& id) override { inner_.forget(id); }

 private:
  template <class Call>
  void timed(StoreOp op, Call&& call) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto seconds = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    try {
      call();
    } catch (const LeaseLost&) {
      metrics_.lease_lost();
      metrics_.store(op, seconds(), true);
      throw;
    } catch (...) {
      metrics_.store(op, seconds(), true);
      throw;
    }
    metrics_.store(op, seconds(), false);
  }

  StateStore& inner_;
  Metrics& metrics_;
};

}  // namespace ralign::server
