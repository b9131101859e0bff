// Where curves touch: each other and the domain boundary. Before a solve
// the curves of a document are connected, so that every place where they
// meet becomes one mesh node on all of them (a pin of each curve there):
//   * a pinned point (end, corner, prescribed) on or near the boundary of a
//     plane mesh is moved onto it (Tuning::boundary_snap) and taken by a
//     boundary node;
//   * a pinned point on or near another curve's pinned point is moved onto
//     it (points given in several curves, Y meetings), and one on or near
//     another curve onto that curve (a T), which gets a pin there
//     (Tuning::junction_snap);
//   * two curves that cross (an X) both get a pin at the crossing.
// Every point moved is reported with the distance.
#pragma once

#include <vector>

#include "ralign/curve_spec.hpp"
#include "ralign/report.hpp"
#include "ralign/spline.hpp"
#include "state/reference_mesh.hpp"

namespace ralign {

struct CurveNetwork {
  std::vector<Curve> curves;  // built, with pins where they meet
  std::vector<CurveSnap> snaps;
  int meetings = 0;  // pins added or shared: T, X, shared points, boundary places
};

// The specs have passed check_curves. `boundary`: snap onto the domain
// boundary (plane meshes; a surface's boundary is left alone).
CurveNetwork connect_curves(const std::vector<CurveSpec>& specs, const ReferenceMesh& ref,
                            bool boundary, const Tuning& tuning);

// The element size of the reference mesh at x (the mean edge length of the
// nodes of the triangle there, or of the nearest boundary edge's node).
double element_size_at(const ReferenceMesh& ref, const Vec2& x);

}  // namespace ralign
