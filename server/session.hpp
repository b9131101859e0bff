// One alignment session: a reference mesh with its Aligner, and the time
// window state of ralign.proto's coupling semantics.
//
// The Aligner's committed state is always the base of the open window.
// `pending_` is the last ALIGNED iteration of that window; it becomes the
// Aligner's committed state when a step for a greater window arrives. Steps
// of one session run one at a time (mutex_); different sessions run
// concurrently.
#pragma once

#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "ralign/aligner.hpp"

namespace ralign::server {

// One step of a session: a window, an iteration in it, the curves.
struct StepRequest {
  long window = 0;
  int iteration = 0;
  std::vector<CurveSpec> curves;
};

// What a step did. Positions are empty when the report is Rejected.
struct StepOutcome {
  AlignReport report;
  std::vector<Vec3> base;       // committed positions the step started from
  std::vector<Vec3> positions;  // positions reached
  long window = 0;              // the session's window after the step
};

// A copy of a session's positions for GetMesh.
struct MeshSnapshot {
  std::vector<Vec3> current;    // pending if any, else committed
  std::vector<Vec3> committed;  // base of the open window
  std::vector<Vec3> reference;
  std::vector<Triangle> triangles;
  std::optional<long> window;
  bool has_pending = false;
};

class Session {
 public:
  Session(std::string id, Mesh reference, AlignOptions options);

  const std::string& id() const { return id_; }
  int num_nodes() const { return num_nodes_; }

  // Runs one step (ralign.proto, "Time windows and iterations"). Throws
  // InputError for a window lower than the open one, for malformed curves and
  // for curves the solver refuses (a curve leaving the mesh); the session is
  // then unchanged.
  StepOutcome step(const StepRequest& request);
  MeshSnapshot snapshot() const;
  std::optional<long> window() const;
  const std::vector<Vec3>& reference_positions() const { return aligner_.reference().nodes; }
  // Back to the reference mesh with no open window.
  void reset();

  // At most one Track stream a session: begin_stream() is false when one is
  // already attached.
  bool begin_stream();
  void end_stream();
  bool streaming() const { return streaming_.load(); }

  // Closed sessions are gone from the store; a stream still holding one stops.
  void mark_closed() { closed_.store(true); }
  bool closed() const { return closed_.load(); }

  void touch();
  std::chrono::steady_clock::time_point last_used() const;

 private:
  std::vector<Vec3> committed_positions() const;

  const std::string id_;
  const int num_nodes_;
  mutable std::mutex mutex_;  // guards everything below
  Aligner aligner_;
  std::optional<long> window_;
  std::optional<AlignmentState> pending_;

  std::atomic<bool> streaming_{false};
  std::atomic<bool> closed_{false};
  std::atomic<std::chrono::steady_clock::rep> last_used_;
};

}  // namespace ralign::server
