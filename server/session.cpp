#include "session.hpp"

#include <utility>

#include "ralign/errors.hpp"

namespace ralign::server {

Session::Session(std::string id, Mesh reference, AlignOptions options)
    : id_(std::move(id)),
      num_nodes_(reference.num_nodes()),
      aligner_(std::move(reference), options) {
  touch();
}

StepOutcome Session::step(const StepRequest& request) {
  std::lock_guard<std::mutex> lock(mutex_);
  touch();
  if (request.window < 0) {
    throw InputError("window " + std::to_string(request.window) + " is negative");
  }
  if (window_ && request.window < *window_) {
    throw InputError("window " + std::to_string(request.window) +
                     " is lower than the session's open window " + std::to_string(*window_));
  }
  check_curves(request.curves);  // malformed curves change nothing

  // A greater window closes the open one: its last aligned iteration becomes
  // the base. Undone if the solver refuses the curves.
  const bool opens = !window_ || request.window > *window_;
  std::optional<AlignmentState> undo;
  if (opens && pending_) {
    undo = aligner_.state();
    aligner_.commit(*pending_);
  }
  Alignment result;
  try {
    result = aligner_.solve(request.curves, Start::Warm);
  } catch (...) {
    if (undo) aligner_.commit(std::move(*undo));
    throw;
  }
  if (opens) {
    window_ = request.window;
    pending_.reset();
  }

  StepOutcome out;
  out.base = committed_positions();
  out.window = *window_;
  if (result.report.status != AlignStatus::Rejected) out.positions = result.state.positions;
  if (result.report.status == AlignStatus::Aligned) pending_ = std::move(result.state);
  out.report = std::move(result.report);
  touch();
  return out;
}

MeshSnapshot Session::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  MeshSnapshot s;
  s.committed = committed_positions();
  s.current = pending_ ? pending_->positions : s.committed;
  s.reference = aligner_.reference().nodes;
  s.triangles = aligner_.reference().triangles;
  s.window = window_;
  s.has_pending = pending_.has_value();
  return s;
}

std::optional<long> Session::window() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return window_;
}

void Session::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  aligner_.reset();
  window_.reset();
  pending_.reset();
  touch();
}

bool Session::begin_stream() {
  bool expected = false;
  return streaming_.compare_exchange_strong(expected, true);
}

void Session::end_stream() {
  streaming_.store(false);
  touch();
}

void Session::touch() {
  last_used_.store(std::chrono::steady_clock::now().time_since_epoch().count());
}

std::chrono::steady_clock::time_point Session::last_used() const {
  return std::chrono::steady_clock::time_point(
      std::chrono::steady_clock::duration(last_used_.load()));
}

// The committed state before any alignment may be empty; it is the reference.
std::vector<Vec3> Session::committed_positions() const {
  const auto& p = aligner_.state().positions;
  return p.empty() ? aligner_.reference().nodes : p;
}

}  // namespace ralign::server
