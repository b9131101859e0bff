// The state an alignment leaves behind, from which the next time step
// warm-starts: current positions, which node is on which curve (segment and
// parameter), which nodes are pinned or forced, and the curves themselves.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "ralign/quality.hpp"
#include "ralign/spline.hpp"

namespace ralign {

enum class NodeRole : std::uint8_t {
  Free,        // smoothed freely
  Fixed,       // mesh boundary (or otherwise held)
  OnBoundary,  // boundary node that moves along its straight boundary line
  OnCurve,     // projected: moves along its curve
  Pinned,      // sits on an end, corner or prescribed point of a curve
  Forced,      // forced projection (section 4.3): held while its neighbours untangle
  OnWall       // boundary node where a curve runs along the boundary: it interpolates it there
};

// The roles of a node that sits on a curve.
inline bool is_curve_role(NodeRole r) {
  return r == NodeRole::OnCurve || r == NodeRole::Pinned || r == NodeRole::Forced ||
         r == NodeRole::OnWall;
}

struct CurvePlace {
  int curve = -1;
  int segment = -1;
  double t = 0;
  int pin = -1;  // for Pinned: the index in Curve::pins of the place it sits on
};

struct AlignmentState {
  std::vector<Vec3> positions;    // #V current node positions
  std::vector<NodeRole> role;     // #V
  std::vector<CurvePlace> place;  // #V, meaningful for OnCurve / Pinned / Forced
  // Further curve memberships of pinned nodes shared by several curves (a
  // point where curves meet): node and place.
  std::vector<std::pair<int, CurvePlace>> extra_places;
  std::vector<Curve> curves;  // the curves this state is aligned to
  bool aligned = false;       // positions come from an alignment (else: the reference)
  QualitySummary quality;     // of the positions, when has_quality
  bool has_quality = false;
  // Mean ratio of each triangle (#T, or empty): the next step recomputes
  // only the triangles it moves. Like quality, it must describe positions:
  // leave it empty (and has_quality false) in a state made by hand.
  std::vector<double> triangle_quality;
};

// What a step changes in the state it started from: the nodes whose
// position, role or curve place differ, with their new values, the
// triangles whose quality differs, and the state's small parts whole. A
// warm step on a large mesh changes a small part of it, so this is what
// the step costs to keep, to send and to store.
struct StateChange {
  std::vector<int> nodes;  // each once
  std::vector<Vec3> positions;
  std::vector<NodeRole> role;
  std::vector<CurvePlace> place;
  // The new qualities: of every triangle (whole_quality) or of `triangles`.
  std::vector<int> triangles;
  std::vector<double> triangle_quality;
  bool whole_quality = false;
  // The new state's small parts.
  std::vector<std::pair<int, CurvePlace>> extra_places;
  std::vector<Curve> curves;
  bool aligned = false;
  QualitySummary quality;
  bool has_quality = false;

  int size() const { return static_cast<int>(nodes.size()); }
};

// Applies `change` to `state` (of the mesh it was made for) and returns the
// change that undoes it. Costs what the change holds.
StateChange apply_change(AlignmentState& state, StateChange change);

// The one change that does `first` and then `then` (made over the state
// `first` leads to).
StateChange combine(StateChange first, const StateChange& then);

// The change from `from` to `to`, two states of one mesh: every node and
// triangle compared.
StateChange change_between(const AlignmentState& from, const AlignmentState& to);

}  // namespace ralign
