// One projecting/smoothing iteration over the active nodes: on-curve nodes
// move along their curve (or are extracted when no longer admissible),
// free nodes near a curve are projected when projectable, boundary nodes
// move along their boundary line, every other movable node is smoothed
// (and untangled) by the local optimiser.
#pragma once

#include <vector>

#include "state/mesh_state.hpp"
#include "state/schedule.hpp"
#include "sweep/problem.hpp"

namespace ralign {

struct SweepStats {
  int visited = 0;
  int moved = 0;
  int projected = 0;
  int extracted = 0;
  double largest_move = 0;  // of a node, in its element sizes
};

SweepStats sweep(const Problem& p, MeshState& s, Schedule& sched);

// Forced nodes whose local mesh has become valid go back to moving along their curve.
int release_forced(const Problem& p, MeshState& s, Schedule& sched);

// Count of triangles the geometry calls inverted at the current positions.
// When the run started with none, only the triangles at touched nodes are
// looked at.
int count_inverted(const Problem& p, const MeshState& s);
// The triangles with a touched node, each once.
std::vector<int> touched_triangles(const Problem& p, const MeshState& s);

}  // namespace ralign
