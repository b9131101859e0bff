// Dihedral-angle feature nodes of a surface mesh: the nodes on an edge whose
// two triangles meet at an angle above a threshold. On a surface they stay
// fixed, so the surface keeps its sharp edges.
#pragma once

#include <vector>

#include "mesh/topology.hpp"
#include "ralign/mesh.hpp"

namespace ralign {

// #V flags: 1 for a node on an edge sharper than `degrees`.
std::vector<char> feature_nodes(const Mesh& mesh, const Topology& topo, double degrees);

}  // namespace ralign
