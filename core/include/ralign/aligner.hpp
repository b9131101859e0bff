// The projecting/smoothing aligner (sections 2-4 of the paper). It holds a
// reference mesh, its topology and the committed alignment state, and can be
// called again with moved curves (warm start from the committed state).
//
// solve() is pure: it never changes the aligner. align() and advance() commit
// the new state only when every curve is aligned, so a step that cannot be
// aligned leaves the aligner as it was. Each takes an optional StopCheck,
// polled before every sweep and before a cold fall-back: when it returns
// true the call throws Cancelled and nothing is committed.
#pragma once

#include <vector>

#include "ralign/alignment_state.hpp"
#include "ralign/curve_spec.hpp"
#include "ralign/mesh.hpp"
#include "ralign/options.hpp"
#include "ralign/point_location.hpp"
#include "ralign/report.hpp"
#include "ralign/stop_check.hpp"
#include "ralign/surface.hpp"
#include "ralign/topology.hpp"

namespace ralign {

struct Alignment {
  AlignReport report;
  AlignmentState state;
};

enum class Start { Cold, Warm };

class Aligner {
 public:
  // Throws MeshError if the mesh fails check_mesh. Triangles are oriented
  // consistently; an inverted starting mesh is accepted (and untangled).
  explicit Aligner(Mesh reference, AlignOptions options = {});

  // Cold: from the reference mesh. Warm: from the committed state, falling
  // back to cold when the warm start cannot reach a full alignment, or when
  // it ends below 0.85 of its starting minimum quality and cold does better.
  // Throws CurveError for a malformed document or a curve leaving the mesh,
  // Cancelled when `stop` says so.
  Alignment solve(const std::vector<CurveSpec>& curves, Start start,
                  const StopCheck& stop = {}) const;

  // solve(Cold) + commit if aligned.
  AlignReport align(const std::vector<CurveSpec>& curves, const StopCheck& stop = {});
  // solve(Warm) + commit if aligned.
  AlignReport advance(const std::vector<CurveSpec>& curves, const StopCheck& stop = {});

  void commit(AlignmentState state);
  void reset();  // back to the reference mesh, no alignment

  const Mesh& reference() const { return reference_; }
  const Topology& topology() const { return topology_; }
  const AlignOptions& options() const { return options_; }
  void set_options(const AlignOptions& o);
  const AlignmentState& state() const { return state_; }
  Mesh current_mesh() const;  // reference topology at the committed positions

  int reference_inverted() const { return reference_inverted_; }

 private:
  // The cold start: reference positions, boundary and feature roles.
  AlignmentState make_reference_state() const;
  // Throws CurveError when a curve leaves the mesh.
  void check_inside(const std::vector<Curve>& curves) const;
  // Surfaces: every curve must lift onto the surface exactly once.
  void check_lift(const std::vector<Curve>& curves, const ReferenceSurface& surface) const;
  // True when the mesh is not in the plane z = 0 or the curves' plane is tilted.
  bool surface_mode(const CurvePlane& plane) const;
  Alignment solve_from(const AlignmentState& start, std::vector<Curve> curves, bool warm,
                       const ReferenceSurface* surface, const StopCheck& stop) const;

  Mesh reference_;
  Topology topology_;
  std::vector<double> node_size_;  // mean edge length at each node
  AlignOptions options_;
  AlignmentState state_;
  AlignmentState reference_state_;  // make_reference_state() for the current options
  TriangleLocator locator_;
  int reference_inverted_ = 0;
  QualitySummary reference_quality_;
  std::vector<double> reference_triangle_quality_;
  bool planar_ = true;
};

}  // namespace ralign
