// What an operator watches, in the Prometheus text format (exposition
// format 0.0.4), served by metrics_http.hpp on --metrics-listen: steps by
// status and their latency, fallbacks and relaxed-epsilon steps, sessions
// held, lease take-overs and losses, restores, the store's latency by
// operation, and the memory estimate against its limit. Counters are
// atomics, so recording costs a step next to nothing; render() reads them.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <string>

#include "ralign/report.hpp"

namespace ralign::server {

// A histogram with fixed bucket bounds (seconds), Prometheus's cumulative
// buckets written by render().
class Histogram {
 public:
  static constexpr std::size_t kBuckets = 14;
  explicit Histogram(const std::array<double, kBuckets>& bounds) : bounds_(bounds) {}
  void observe(double seconds);
  // The `name` family's lines, with `labels` ("" or `op="commit"`).
  void render(std::string& out, const std::string& name, const std::string& labels) const;

 private:
  const std::array<double, kBuckets> bounds_;
  std::array<std::atomic<std::uint64_t>, kBuckets> counts_{};
  std::atomic<std::uint64_t> count_{0};
  std::atomic<std::uint64_t> sum_micros_{0};
};

// What the gauges read when rendered.
struct Gauges {
  long sessions = 0;            // held by this server
  long memory_bytes = 0;        // the estimate admission counts (memory_estimate.hpp)
  long memory_limit_bytes = 0;  // --max-memory-mb; 0: none
  bool serving = true;          // false once draining
  long takeovers = 0;           // sessions loaded from a shared store with their lease
};

// How a step ended, for ralign_steps_total{status=...}.
enum class StepEnd { Aligned, Incomplete, Rejected, Refused, Cancelled, Failed };

// The operations of a store (state_store.hpp) that are timed.
enum class StoreOp { Insert, Commit, Window, Remove, Load, Confirm, Sweep };

class Metrics {
 public:
  Metrics();
  // A step solved: its status, compute and call time, whether it fell back
  // to a cold start or relaxed epsilon.
  void step(const AlignReport& report, double call_seconds);
  // A step that ended before a result: refused (bad window or curves, base
  // mismatch), cancelled, or failed.
  void step_ended(StepEnd end, double call_seconds);
  void lease_lost() { ++leases_lost_; }
  // A call of a session without the x-ralign-session header (a proxy cannot
  // route it).
  void unrouted() { ++unrouted_; }
  void restored(long sessions) { restored_ += static_cast<std::uint64_t>(sessions); }
  void store(StoreOp op, double seconds, bool failed);

  std::string render(const Gauges& g) const;

 private:
  static constexpr std::size_t kEnds = 6, kOps = 7;
  std::array<std::atomic<std::uint64_t>, kEnds> steps_{};
  std::atomic<std::uint64_t> fallbacks_{0}, relaxed_{0}, leases_lost_{0}, restored_{0},
      unrouted_{0};
  Histogram step_seconds_;
  std::array<Histogram, kOps> store_seconds_;
  std::array<std::atomic<std::uint64_t>, kOps> store_errors_{};
};

}  // namespace ralign::server
