#include "session.hpp"

#include <algorithm>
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

namespace {

// The nodes a change moves from `from` (ascending), where they were and
// where they go: what a step's reply carries.
void moved_nodes(const AlignmentState& from, const StateChange& change, StepOutcome& out) {
  std::vector<int> order(change.nodes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return change.nodes[a] < change.nodes[b]; });
  for (int i : order) {
    const int v = change.nodes[i];
    if (change.positions[i] == from.positions[v]) continue;
    out.moved.push_back(v);
    out.moved_from.push_back(from.positions[v]);
    out.moved_to.push_back(change.positions[i]);
  }
}

}  // namespace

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
  std::optional<StateChange> opened, undo_opened, undo_step;
  if (opens) {
    if (pending_) {  // C := C + P, undone if the step fails
      opened = std::move(*pending_);
      pending_.reset();
      undo_opened = aligner_.commit(*opened);
      next.committed_window = *marks_.window;
      ++next.commit;
    }
    next.window = request.window;
    next.closed = false;
  }

  StepOutcome out;
  Step result;
  bool commit_now = false;
  try {
    result = aligner_.step(request.curves, Start::Warm, stop);
    poll_stop(&stop, "before the step's result was kept");
    out.base_window = next.committed_window;
    out.base_commit = next.commit;
    const bool rejected = result.report.status == AlignStatus::Rejected;
    if (!rejected) moved_nodes(aligner_.state(), result.change, out);
    if (!rejected && request.include_positions) {
      out.positions = aligner_.state().positions;
      for (int i = 0; i < result.change.size(); ++i)
        out.positions[result.change.nodes[i]] = result.change.positions[i];
    }
    commit_now = request.converged && !rejected;
    if (commit_now) {
      next.committed_window = request.window;
      ++next.commit;
      next.closed = true;
    }
    // The database holds C as it was before this step (commit
    // marks_.commit); what leads from it to the new C is the opened P and,
    // for a converged step, its own result.
    std::vector<const StateChange*> changes;
    if (opened) changes.push_back(&*opened);
    if (commit_now) {
      changes.push_back(&result.change);
      undo_step = aligner_.commit(result.change);
    }
    if (db_ && !changes.empty()) {
      db_->save_commit(id_, next, &aligner_.state(), changes, marks_.commit);
    } else if (db_ && opens) {
      db_->save_window(id_, next);
    }
  } catch (...) {
    if (undo_step) aligner_.commit(std::move(*undo_step));
    if (undo_opened) {
      aligner_.commit(std::move(*undo_opened));
      pending_ = std::move(opened);
    }
    throw;
  }

  if (opens || commit_now) pending_.reset();
  if (!commit_now && result.report.status == AlignStatus::Aligned)
    pending_ = std::move(result.change);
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
  if (arrays.current) {
    s.current = committed_positions();
    if (pending_)
      for (int i = 0; i < pending_->size(); ++i)
        s.current[pending_->nodes[i]] = pending_->positions[i];
  }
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

QualitySummary Session::current_quality() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pending_ && pending_->has_quality ? pending_->quality : aligner_.state().quality;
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
