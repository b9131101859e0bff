// Which nodes go on a surface. Every node near it keeps its own side (the
// sign of its signed distance in the reference), except the ones chosen to
// go on the surface, which must cover every edge joining the two sides (a
// vertex cover of the crossing edges), with no tetrahedron having all four
// nodes chosen (it would be flat). Every tetrahedron then has its unchosen
// nodes on one side, takes that side, and the faces between tetrahedra of
// the two sides, all of whose nodes are chosen, form the interface: closed
// by construction, as the boundary of a union of tetrahedra.
//
// The cover is chosen greedily, the cheaper node of each crossing edge
// first (the nearer to the surface for its size: it moves least), and
// then mended where a tetrahedron has all four nodes chosen: one of them is
// let go when its crossing edges stay covered without it, or else let go
// with its crossing neighbours chosen instead.
#pragma once

#include <vector>

#include "volume/volume_problem.hpp"

namespace ralign {

struct InterfaceChoice {
  std::vector<int> nodes;  // to be put on the surface, ascending
  // #V: the side a node near the surface is kept on (-1, +1), 0 for a
  // chosen node, 2 for one not near it.
  std::vector<signed char> side;
};

InterfaceChoice choose_interface(const VolumeProblem& p, int k);

}  // namespace ralign
