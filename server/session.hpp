// One alignment session: a reference mesh with its Aligner, and the time
// window state of ralign.proto's coupling semantics (the table in its
// header).
//
// The Aligner's committed state is C, the base of the session's window.
// `pending_` is P, the last ALIGNED iteration of the open window; it becomes
// C when a step for a greater window arrives, and a converged step makes
// its own result C at once. Every change of C or W is written to the
// session database (when there is one) before the step returns, and before
// the session changes in memory, so a failed write leaves the session as it
// was. Steps of one session run one at a time (mutex_); different sessions
// run concurrently.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ralign/aligner.hpp"
#include "window_state.hpp"

namespace ralign::server {

class StateStore;

// One step of a session: a window, an iteration in it, the curves.
struct StepRequest {
  long window = 0;
  int iteration = 0;
  bool converged = false;  // the converged iteration of its window: commit it at once
  std::vector<CurveSpec> curves;
  std::optional<long> expect_base_commit;  // refuse the step on any other base
  bool include_positions = false;          // every node's position in the outcome
};

// The step's base would not have the commit number the request expects
// (ABORTED); nothing changed.
struct BaseMismatch : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What a step did; nothing moved when the report is Rejected.
struct StepOutcome {
  AlignReport report;
  // The nodes moved from the committed positions the step started from,
  // ascending, with where they were and where they are.
  std::vector<int> moved;
  std::vector<Vec3> moved_from, moved_to;
  std::vector<Vec3> positions;  // every node's, when the request asked for them
  long base_window = -1;        // the window C came from when the step started (-1: reference)
  long base_commit = 0;         // and its commit number
  bool committed = false;       // the positions are C now (a converged step)
  WindowState after;            // the session's marks after the step
};

// Which arrays a snapshot copies (GetMesh's field selection).
struct ArraySelection {
  bool current = true, committed = true, reference = true, triangles = true;
};

// A copy of a session's positions for GetMesh.
struct MeshSnapshot {
  std::vector<Vec3> current;    // pending if any, else committed
  std::vector<Vec3> committed;  // base of the session's window
  std::vector<Vec3> reference;
  std::vector<Triangle> triangles;
  int num_nodes = 0, num_triangles = 0;
  WindowState marks;
  bool has_pending = false;
};

// A session as the database gave it back.
struct RestoredState {
  WindowState marks;
  std::optional<AlignmentState> committed;  // none: the reference state
};

class Session {
 public:
  // `db` may be null (no persistence); the caller has stored the new session.
  Session(std::string id, std::string owner, Mesh reference, AlignOptions options, StateStore* db,
          long memory_estimate);
  // A restored session.
  Session(std::string id, std::string owner, Mesh reference, AlignOptions options, StateStore* db,
          long memory_estimate, RestoredState restored);

  const std::string& id() const { return id_; }
  // A hash of the creator's token ("" with tokens off).
  const std::string& owner() const { return owner_; }
  int num_nodes() const { return num_nodes_; }
  int num_triangles() const { return num_triangles_; }
  long memory_estimate() const { return memory_estimate_; }
  const Mesh& reference() const { return aligner_.reference(); }
  const AlignOptions& options() const { return aligner_.options(); }

  // Runs one step (ralign.proto, "Time windows and iterations"). Throws
  // InputError for a refused window, malformed curves and curves the solver
  // refuses (a curve leaving the mesh); BaseMismatch for a base of another
  // commit number than the request expects; Cancelled when `stop` says so
  // before the step is done; StorageError when the database cannot be
  // written. In every one of these cases the session is unchanged.
  StepOutcome step(const StepRequest& request, const StopCheck& stop = {});
  MeshSnapshot snapshot(ArraySelection arrays = {}) const;
  WindowState marks() const;
  // The quality of the session's current mesh (its pending iteration if the
  // window has one, else the committed state): what a refused step leaves.
  QualitySummary current_quality() const;
  const std::vector<Vec3>& reference_positions() const { return aligner_.reference().nodes; }
  // Back to the reference mesh with no window (commit + 1).
  void reset();

  // At most one Track stream a session: begin_stream() is false when one is
  // already attached. `cancel` ends the stream (cancel_silent_stream).
  bool begin_stream(std::function<void()> cancel);
  void end_stream();
  bool streaming() const { return streaming_.load(); }
  // The attached stream received a frame and starts its step (in_step), or
  // has sent the step's result and waits for the next frame.
  void stream_activity(bool in_step);
  // Ends the attached stream when it is waiting for a frame and has been
  // since before `cutoff`. True when it did.
  bool cancel_silent_stream(std::chrono::steady_clock::time_point cutoff);

  // Closed sessions are gone from the store; a stream still holding one stops.
  void mark_closed() { closed_.store(true); }
  bool closed() const { return closed_.load(); }

  void touch();
  std::chrono::steady_clock::time_point last_used() const;

 private:
  std::vector<Vec3> committed_positions() const;
  // Checks a step's window against the marks; InputError when refused.
  void check_window(long window) const;

  const std::string id_;
  const std::string owner_;
  const int num_nodes_, num_triangles_;
  const long memory_estimate_;
  StateStore* const db_;
  mutable std::mutex mutex_;  // guards everything below
  Aligner aligner_;
  WindowState marks_;
  std::optional<StateChange> pending_;  // over the committed state

  std::atomic<bool> streaming_{false};
  std::atomic<bool> closed_{false};
  std::atomic<std::chrono::steady_clock::rep> last_used_;
  std::mutex stream_mutex_;  // guards the three below
  std::function<void()> cancel_stream_;
  std::chrono::steady_clock::time_point stream_heard_;
  bool stream_in_step_ = false;
};

}  // namespace ralign::server
