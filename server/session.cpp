#include "session.hpp"

#include <stdexcept>
#include <utility>

#include "ralign/errors.hpp"
#include "state_store.hpp"

namespace ralign::server {

Session::Session(std::string id, std::string owner, Mesh reference, AlignOptions options,
                 StateStore* db, long memory_estimate)
    : id_(std::move(id)),
      owner_(std::move(owner)),
      num_nodes_(reference.num_nodes()),
      num_triangles_(reference.num_triangles()),
      memory_estimate_(memory_estimate),
      db_(db),
      aligner_(std::move(reference), options) {
  touch();
}

Session::Session(std::string id, std::string owner, Mesh reference, AlignOptions options,
                 StateStore* db, long memory_estimate, RestoredState restored)
    : Session(std::move(id), std::move(owner), std::move(reference), options, db, memory_estimate) {
  if (restored.committed) {
    const AlignmentState& c = *restored.committed;
    const auto nt = static_cast<std::size_t>(num_triangles_);
    if (c.positions.size() != static_cast<std::size_t>(num_nodes_) ||
        !(c.triangle_quality.empty() || c.triangle_quality.size() == nt)) {
      throw std::runtime_error("stored state has " + std::to_string(c.positions.size()) +
                               " positions and " + std::to_string(c.triangle_quality.size()) +
                               " triangle qualities for a mesh of " + std::to_string(num_nodes_) +
                               " nodes and " + std::to_string(nt) + " triangles");
    }
    aligner_.commit(std::move(*restored.committed));
  }
  marks_ = restored.marks;
}

void Session::check_window(long window) const {
  const std::string w = "window " + std::to_string(window);
  if (window < 0) throw InputError(w + " is negative");
  if (!marks_.window) return;
  if (window < *marks_.window) {
    throw InputError(w + " is lower than the session's window " + std::to_string(*marks_.window));
  }
  if (window == *marks_.window && marks_.closed) {
    throw InputError(w + " was committed by a converged iteration (commit " +
                     std::to_string(marks_.commit) + "): the next step must name a greater window");
  }
}

StepOutcome Session::step(const StepRequest& request, const StopCheck& stop) {
  std::lock_guard<std::mutex> lock(mutex_);
  touch();
  check_window(request.window);
  check_curves(request.curves);  // malformed curves change nothing

  // A greater window closes the open one: its pending iteration becomes C.
  // Undone unless the step gets as far as being kept.
  const bool opens = !marks_.window || request.window > *marks_.window;
  const long base_commit = marks_.commit + (opens && pending_ ? 1 : 0);
  if (request.expect_base_commit && *request.expect_base_commit != base_commit) {
    throw BaseMismatch("window " + std::to_string(request.window) + " would start from commit " +
                       std::to_string(base_commit) + ", the step expects commit " +
                       std::to_string(*request.expect_base_commit) + "; nothing changed");
  }
  WindowState next = marks_;
  std::optional<AlignmentState> undo;
  if (opens) {
    if (pending_) {  // moved, not copied: swapped back if the step fails
      undo = aligner_.exchange(std::move(*pending_));
      pending_.reset();
      next.committed_window = *marks_.window;
      ++next.commit;
    }
    next.window = request.window;
    next.closed = false;
  }

  StepOutcome out;
  Alignment result;
  bool commit_now = false;
  try {
    result = aligner_.solve(request.curves, Start::Warm, stop);
    poll_stop(&stop, "before the step's result was kept");
    out.base = committed_positions();
    out.base_window = next.committed_window;
    out.base_commit = next.commit;
    commit_now = request.converged && result.report.status != AlignStatus::Rejected;
    if (commit_now) {
      next.committed_window = request.window;
      ++next.commit;
      next.closed = true;
    }
    // The database holds the committed state as it was before this step
    // (commit marks_.commit): undo's, when opening the window committed the
    // pending iteration.
    const AlignmentState& stored = undo ? *undo : aligner_.state();
    if (db_ && commit_now) {
      db_->save_commit(id_, next, &result.state, &stored, marks_.commit);
    } else if (db_ && undo) {
      db_->save_commit(id_, next, &aligner_.state(), &stored, marks_.commit);
    } else if (db_ && opens) {
      db_->save_window(id_, next);
    }
  } catch (...) {
    if (undo) pending_ = aligner_.exchange(std::move(*undo));
    throw;
  }

  if (result.report.status != AlignStatus::Rejected) out.positions = result.state.positions;
  if (opens || commit_now) pending_.reset();
  if (commit_now) {
    aligner_.commit(std::move(result.state));
  } else if (result.report.status == AlignStatus::Aligned) {
    pending_ = std::move(result.state);
  }
  marks_ = next;
  out.committed = commit_now;
  out.after = marks_;
  out.report = std::move(result.report);
  touch();
  return out;
}

MeshSnapshot Session::snapshot(ArraySelection arrays) const {
  std::lock_guard<std::mutex> lock(mutex_);
  MeshSnapshot s;
  if (arrays.committed) s.committed = committed_positions();
  if (arrays.current) s.current = pending_ ? pending_->positions : committed_positions();
  if (arrays.reference) s.reference = aligner_.reference().nodes;
  if (arrays.triangles) s.triangles = aligner_.reference().triangles;
  s.num_nodes = num_nodes_;
  s.num_triangles = num_triangles_;
  s.marks = marks_;
  s.has_pending = pending_.has_value();
  return s;
}

WindowState Session::marks() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return marks_;
}

void Session::reset() {
  std::lock_guard<std::mutex> lock(mutex_);
  WindowState next;
  next.commit = marks_.commit + 1;
  if (db_) db_->save_commit(id_, next, nullptr);
  aligner_.reset();
  marks_ = next;
  pending_.reset();
  touch();
}

bool Session::begin_stream(std::function<void()> cancel) {
  bool expected = false;
  if (!streaming_.compare_exchange_strong(expected, true)) return false;
  std::lock_guard lock(stream_mutex_);
  cancel_stream_ = std::move(cancel);
  stream_heard_ = std::chrono::steady_clock::now();
  stream_in_step_ = false;
  return true;
}

void Session::end_stream() {
  {
    std::lock_guard lock(stream_mutex_);
    cancel_stream_ = nullptr;
  }
  streaming_.store(false);
  touch();
}

void Session::stream_activity(bool in_step) {
  std::lock_guard lock(stream_mutex_);
  stream_heard_ = std::chrono::steady_clock::now();
  stream_in_step_ = in_step;
}

bool Session::cancel_silent_stream(std::chrono::steady_clock::time_point cutoff) {
  std::lock_guard lock(stream_mutex_);
  if (!cancel_stream_ || stream_in_step_ || stream_heard_ >= cutoff) return false;
  cancel_stream_();
  cancel_stream_ = nullptr;  // once
  return true;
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
