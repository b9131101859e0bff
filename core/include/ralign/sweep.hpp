// One projecting/smoothing iteration over the active nodes: on-curve nodes
// slide along their curve (or are extracted when no longer admissible),
// free nodes near a curve are projected when projectable, every other
// movable node is smoothed (and untangled) by the local optimiser.
#pragma once

#include "ralign/workspace.hpp"

namespace ralign {

struct SweepStats {
  int visited = 0;
  int moved = 0;
  int projected = 0;
  int extracted = 0;
};

SweepStats sweep(Workspace& ws);

// Forced nodes whose local mesh has become valid go back to sliding on their curve.
int release_forced(Workspace& ws);

// Count of triangles with non-positive area at the current positions (on a
// surface: turned against the reference normal). When the run started with
// none, only the triangles at touched nodes are looked at.
int count_inverted(const Workspace& ws);
// The triangles with a touched node, each once.
std::vector<int> touched_triangles(const Workspace& ws);

}  // namespace ralign
