// Prescribed points, corners and the ends of open curves (section 4.3): each
// must be a mesh node. The node chosen is, among the movable nodes close to
// the point, the one whose local mesh N(q) has the best quality when it is
// relocated there.
#pragma once

#include "ralign/mesh_state.hpp"
#include "ralign/problem.hpp"
#include "ralign/schedule.hpp"

namespace ralign {

// Curve place of point index p of curve c (segment p, t = 0; the last
// point of an open curve is the end of the last segment).
CurvePlace point_place(const Curve& curve, int c, int p);

// Pins every pinned point that has no node yet. Returns how many were
// placed; a point with no valid candidate gets its nearest node anyway (a
// forced placement whose neighbours are then untangled).
int pin_points(const Problem& p, MeshState& s, Schedule& sched);

}  // namespace ralign
