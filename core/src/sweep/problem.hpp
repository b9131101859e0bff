// What a projecting/smoothing run reads and never changes: the reference
// mesh, the options and tuning, the geometry (how nodes are placed), the
// curves with their segment index, and the state the run started from.
// The run moves a MeshState (mesh_state.hpp) following a Schedule
// (schedule.hpp); every module of the middle layer takes the Problem as
// const and only the parts of the other two it changes.
#pragma once

#include <vector>

#include "curves/segment_index.hpp"
#include "geometry/geometry.hpp"
#include "ralign/alignment_state.hpp"
#include "ralign/options.hpp"
#include "ralign/spline.hpp"
#include "ralign/stop_check.hpp"
#include "state/reference_mesh.hpp"

namespace ralign {

struct Problem {
  const ReferenceMesh& ref;
  const AlignOptions& options;
  const Geometry& geometry;
  const std::vector<Curve>& curves;
  const SegmentIndex& index;  // over the curves' segments
  const AlignmentState& start;
  std::vector<int> start_curve_nodes;  // on a curve in the starting state
  double move_tolerance;               // the geometry's "has moved" tolerance, in element sizes
  const StopCheck* stop = nullptr;     // the caller's cancellation, polled before every sweep

  Problem(const ReferenceMesh& ref, const AlignOptions& options, const Geometry& geometry,
          const std::vector<Curve>& curves, const SegmentIndex& index, const AlignmentState& start);

  const Topology& topo() const { return ref.topo; }
  const Tuning& tuning() const { return options.tuning; }
  double size(int v) const { return ref.node_size[v]; }
  int num_nodes() const { return ref.num_nodes(); }
};

// The nodes that are, or may be, on a curve: the starting curve nodes and
// the touched ones, each once, in no particular order.
std::vector<int> curve_node_candidates(const Problem& p, const MeshState& s);
// Key of node v on curve c (its own place or a shared pin); NaN when v is not on c.
double curve_key_of(const MeshState& s, int v, int c);
// Curve order key of a place: segment + t.
inline double curve_key(const CurvePlace& p) { return p.segment + p.t; }
// R_q: the bounding box of the local mesh of node v, in the curves' plane.
Box2 local_box(const Problem& p, const MeshState& s, int v);

}  // namespace ralign
