// A speed limit for the free nodes of a warm step (the mesh velocity):
// an ALE solver feels every jump of a node as mesh velocity, and a node
// that leaves a curve, or makes room for one that joins it, would jump to
// where the smoothing wants it in one step. Limited, it goes there over
// several steps, at most `cap` a step.
#pragma once

#include "state/mesh_state.hpp"
#include "sweep/problem.hpp"

namespace ralign {

// Pulls each touched free node of s back towards its place
// in p.start, so that it moves at most cap in the curves' plane, as far as
// its triangles stay admissible (sigma > epsilon * scale) and no worse than
// `floor` in quality. Curve nodes keep their places. Plane meshes only.
void limit_free_node_speed(const Problem& p, MeshState& s, double cap, double floor);

}  // namespace ralign
