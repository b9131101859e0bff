#include "metrics.hpp"

#include <cstdio>

namespace ralign::server {

namespace {

// A NACA0012 step takes about 3 ms, a million-triangle one about 300 ms.
constexpr std::array<double, Histogram::kBuckets> kStepBounds = {
    0.0005, 0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10};
// A loopback store call takes 0.05 to 1 ms; a large state's write 100 ms.
constexpr std::array<double, Histogram::kBuckets> kStoreBounds = {
    0.00005, 0.0001, 0.0002, 0.0005, 0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.5, 1, 5};

constexpr const char* kEndNames[] = {"aligned", "incomplete", "rejected",
                                     "refused", "cancelled",  "failed"};
constexpr const char* kOpNames[] = {"insert", "commit",  "window", "remove",
                                    "load",   "confirm", "sweep"};

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.9g", v);
  return s;
}

void family(std::string& out, const char* name, const char* type, const char* help) {
  out += "# HELP ";
  out += name;
  out += ' ';
  out += help;
  out += "\n# TYPE ";
  out += name;
  out += ' ';
  out += type;
  out += '\n';
}

void sample(std::string& out, const std::string& name, const std::string& labels, double v) {
  out += name;
  if (!labels.empty()) out += "{" + labels + "}";
  out += ' ' + number(v) + '\n';
}

// A family of one sample without labels.
void single(std::string& out, const char* name, const char* type, const char* help, double v) {
  family(out, name, type, help);
  sample(out, name, "", v);
}

}  // namespace

void Histogram::observe(double seconds) {
  for (std::size_t k = 0; k < kBuckets; ++k) {
    if (seconds <= bounds_[k]) {
      ++counts_[k];
      break;
    }
  }
  ++count_;
  sum_micros_ += static_cast<std::uint64_t>(seconds * 1e6);
}

void Histogram::render(std::string& out, const std::string& name, const std::string& labels) const {
  const std::string sep = labels.empty() ? "" : labels + ",";
  std::uint64_t cumulative = 0;
  for (std::size_t k = 0; k < kBuckets; ++k) {
    cumulative += counts_[k].load();
    sample(out, name + "_bucket", sep + "le=\"" + number(bounds_[k]) + "\"",
           static_cast<double>(cumulative));
  }
  const double count = static_cast<double>(count_.load());
  sample(out, name + "_bucket", sep + "le=\"+Inf\"", count);
  sample(out, name + "_sum", labels, static_cast<double>(sum_micros_.load()) / 1e6);
  sample(out, name + "_count", labels, count);
}

Metrics::Metrics()
    : step_seconds_(kStepBounds), store_seconds_{Histogram(kStoreBounds), Histogram(kStoreBounds),
                                                 Histogram(kStoreBounds), Histogram(kStoreBounds),
                                                 Histogram(kStoreBounds), Histogram(kStoreBounds),
                                                 Histogram(kStoreBounds)} {}

void Metrics::step(const AlignReport& report, double call_seconds) {
  const StepEnd end = report.status == AlignStatus::Aligned      ? StepEnd::Aligned
                      : report.status == AlignStatus::Incomplete ? StepEnd::Incomplete
                                                                 : StepEnd::Rejected;
  ++steps_[static_cast<std::size_t>(end)];
  if (report.fell_back_to_cold) ++fallbacks_;
  if (report.relaxed_epsilon) ++relaxed_;
  step_seconds_.observe(call_seconds);
}

void Metrics::step_ended(StepEnd end, double call_seconds) {
  ++steps_[static_cast<std::size_t>(end)];
  step_seconds_.observe(call_seconds);
}

void Metrics::store(StoreOp op, double seconds, bool failed) {
  const auto k = static_cast<std::size_t>(op);
  store_seconds_[k].observe(seconds);
  if (failed) ++store_errors_[k];
}

std::string Metrics::render(const Gauges& g) const {
  std::string out;
  out.reserve(8192);
  single(out, "ralign_up", "gauge", "1 while the server serves, 0 once it drains.",
         g.serving ? 1 : 0);
  single(out, "ralign_sessions", "gauge", "Sessions this server holds.",
         static_cast<double>(g.sessions));
  family(out, "ralign_steps_total", "counter",
         "Steps by how they ended: solved (aligned, incomplete, rejected) or not (refused: a "
         "bad window, curves or base; cancelled; failed).");
  for (std::size_t k = 0; k < kEnds; ++k) {
    sample(out, "ralign_steps_total", std::string("status=\"") + kEndNames[k] + "\"",
           static_cast<double>(steps_[k].load()));
  }
  family(out, "ralign_step_seconds", "histogram", "A step's time in the server, call to answer.");
  step_seconds_.render(out, "ralign_step_seconds", "");
  single(out, "ralign_fallbacks_total", "counter",
         "Warm steps whose result is a cold alignment from the reference mesh.",
         static_cast<double>(fallbacks_.load()));
  single(out, "ralign_relaxed_epsilon_total", "counter",
         "Steps solved once more with epsilon relaxed, which covered more.",
         static_cast<double>(relaxed_.load()));
  single(out, "ralign_lease_takeovers_total", "counter",
         "Sessions this server loaded from the shared store and took the lease of.",
         static_cast<double>(g.takeovers));
  single(out, "ralign_leases_lost_total", "counter",
         "Writes refused because another replica had taken the session over.",
         static_cast<double>(leases_lost_.load()));
  single(out, "ralign_unrouted_calls_total", "counter",
         "Calls of a session without the x-ralign-session header, which a proxy cannot route.",
         static_cast<double>(unrouted_.load()));
  single(out, "ralign_sessions_restored_total", "counter",
         "Sessions restored from the state directory at start.",
         static_cast<double>(restored_.load()));
  family(out, "ralign_store_seconds", "histogram", "The session store's calls by operation.");
  for (std::size_t k = 0; k < kOps; ++k) {
    store_seconds_[k].render(out, "ralign_store_seconds",
                             std::string("op=\"") + kOpNames[k] + "\"");
  }
  family(out, "ralign_store_errors_total", "counter", "Store calls that failed, by operation.");
  for (std::size_t k = 0; k < kOps; ++k) {
    sample(out, "ralign_store_errors_total", std::string("op=\"") + kOpNames[k] + "\"",
           static_cast<double>(store_errors_[k].load()));
  }
  single(out, "ralign_memory_estimate_bytes", "gauge",
         "The memory admission counts: the server's own, a message in flight, every session.",
         static_cast<double>(g.memory_bytes));
  single(out, "ralign_memory_limit_bytes", "gauge", "--max-memory-mb; 0: no limit.",
         static_cast<double>(g.memory_limit_bytes));
  return out;
}

}  // namespace ralign::server
