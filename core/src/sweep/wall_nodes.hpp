// Where a curve runs along the domain boundary (Curve::wall_runs, found by
// curve_network.hpp), the boundary nodes there interpolate it: they take
// the role OnWall, with their place on the curve, and do not move. They are
// assigned afresh at the start of every solve, since the curves move.
#pragma once

#include "state/mesh_state.hpp"
#include "sweep/problem.hpp"

namespace ralign {

// Returns the number of boundary nodes on a wall run.
int assign_wall_nodes(const Problem& p, MeshState& s);

}  // namespace ralign
