// Where a tetrahedral mesh does not follow a surface, measured on the
// state's positions: a node's side of the surface (the sign of its signed
// distance, 0 on the surface), edges whose two nodes lie strictly on the
// two sides of it, and the tetrahedra that hold such edges.
#pragma once

#include <vector>

#include "volume/volume_problem.hpp"
#include "volume/volume_state.hpp"

namespace ralign {

// #V: -1 inside (or on the side the normals point away from), +1 outside,
// 0 on surface k or not near it.
std::vector<signed char> current_sides(const VolumeProblem& p, const VolumeState& s, int k);

// The edges joining nodes on the two sides, (a, b) with a < b.
std::vector<std::pair<int, int>> crossing_edges(const VolumeProblem& p,
                                                const std::vector<signed char>& side);

// The tetrahedra with nodes on both sides, ascending.
std::vector<int> crossing_tets(const VolumeProblem& p, const std::vector<signed char>& side);

}  // namespace ralign
