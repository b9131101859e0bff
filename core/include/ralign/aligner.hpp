// The projecting/smoothing aligner (sections 2-4 of the paper). It holds a
// reference mesh (built once, never changed) and the committed alignment
// state, and can be called again with moved curves (warm start from the
// committed state).
//
// solve() is pure: it never changes the aligner. align() and advance() commit
// the new state only when every curve is aligned, so a step that cannot be
// aligned leaves the aligner as it was. Which solves a step runs is
// step_policy.hpp's; a single solve is single_solve.hpp's. Each takes an
// optional StopCheck, polled before every solve and every sweep: when it
// returns true the call throws Cancelled and nothing is committed.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "ralign/alignment_state.hpp"
#include "ralign/curve_network.hpp"
#include "ralign/curve_spec.hpp"
#include "ralign/geometry.hpp"
#include "ralign/mesh.hpp"
#include "ralign/mesh_state.hpp"
#include "ralign/options.hpp"
#include "ralign/reference_mesh.hpp"
#include "ralign/report.hpp"
#include "ralign/single_solve.hpp"
#include "ralign/step_policy.hpp"
#include "ralign/stop_check.hpp"

namespace ralign {

class Aligner {
 public:
  // Throws MeshError if the mesh fails check_mesh. Triangles are oriented
  // consistently; an inverted starting mesh is accepted (and untangled).
  explicit Aligner(Mesh reference, AlignOptions options = {});

  // Cold: from the reference mesh. Warm: from the committed state, with the
  // fall-backs of step_policy.hpp. Throws CurveError for a malformed
  // document or a curve leaving the mesh, Cancelled when `stop` says so.
  Alignment solve(const std::vector<CurveSpec>& curves, Start start,
                  const StopCheck& stop = {}) const;

  // solve(Cold) + commit if aligned.
  AlignReport align(const std::vector<CurveSpec>& curves, const StopCheck& stop = {});
  // solve(Warm) + commit if aligned. A warm step that is final as it is
  // (step_policy.hpp) runs in place on the committed state, with the same
  // result: on a large mesh it costs what the step moves.
  AlignReport advance(const std::vector<CurveSpec>& curves, const StopCheck& stop = {});

  void commit(AlignmentState state);
  // commit(state), returning the state it replaces: a caller that may have
  // to undo the commit keeps that rather than a copy (a large mesh's state
  // is tens of megabytes).
  AlignmentState exchange(AlignmentState state);
  void reset();  // back to the reference mesh, no alignment

  const Mesh& reference() const { return ref_.mesh; }
  const Topology& topology() const { return ref_.topo; }
  const ReferenceMesh& reference_mesh() const { return ref_; }
  const AlignOptions& options() const { return options_; }
  void set_options(const AlignOptions& o);
  const AlignmentState& state() const { return state_; }
  Mesh current_mesh() const;  // reference topology at the committed positions

  int reference_inverted() const { return ref_.inverted; }

 private:
  ReferenceMesh ref_;
  AlignOptions options_;
  AlignmentState state_;
  AlignmentState reference_state_;  // reference_state(ref_, options_)
  // With options_.relax_reference: ref_ relaxed (relaxed_reference.hpp),
  // what every solve measures and moves from, and its cold start.
  std::optional<ReferenceMesh> relaxed_;
  std::optional<AlignmentState> relaxed_start_;
  void relax();  // relaxed_ and relaxed_start_ for options_
  const ReferenceMesh& solves_ref() const { return relaxed_ ? *relaxed_ : ref_; }
  const AlignmentState& cold_start() const {
    return relaxed_start_ ? *relaxed_start_ : reference_state_;
  }
  AlignOptions solve_options() const;  // options_, with the tuning of solves from relaxed_
  // state_ loaded for in-place warm steps (advance), built on first use and
  // dropped whenever state_ is replaced; loaded for the curves' plane.
  std::optional<MeshState> work_;
  CurvePlane work_plane_;

  // A document's curves checked and connected, and their geometry.
  struct Prepared {
    CurvePlane plane;
    std::unique_ptr<Geometry> geometry;
    CurveNetwork net;
  };
  Prepared prepare(const std::vector<CurveSpec>& specs) const;
  // solve() on prepared curves; first_warm, when given, is the warm solve's
  // result already (advance's in-place attempt).
  Alignment solve_prepared(const Prepared& prep, Start start, const StopCheck& stop,
                           std::optional<Alignment> first_warm) const;
};

}  // namespace ralign
