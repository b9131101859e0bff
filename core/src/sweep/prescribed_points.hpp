// The places of a curve that must be mesh nodes (section 4.3): the ends of
// an open curve, corners, prescribed points, and where curves meet each
// other or the domain boundary (curve_network.hpp). The node chosen is,
// among the nodes allowed there, the one whose local mesh N(q) has the best
// quality once it is moved there. A place on the boundary is taken by a
// boundary node moving along the boundary (never by an interior node
// pressed against it); any other place by an interior node.
#pragma once

#include "state/mesh_state.hpp"
#include "state/schedule.hpp"
#include "sweep/problem.hpp"

namespace ralign {

// Curve place of pin q of curve c.
CurvePlace pin_place(const Curve& curve, int c, int q);

// Pins every pin that has no node yet. Returns how many were placed; a pin
// with no valid candidate gets its nearest allowed node anyway (a forced
// placement whose neighbours are then untangled).
int pin_points(const Problem& p, MeshState& s, Schedule& sched);

}  // namespace ralign
