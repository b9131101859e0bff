// Adjacency of a tetrahedral mesh, built once, the sibling of Topology
// (topology.hpp): node -> tetrahedra, node -> neighbour nodes, unique edges,
// unique faces with their one or two tetrahedra, the boundary. Every list is
// in ascending order, so the same mesh always gives the same topology.
#pragma once

#include <array>
#include <vector>

#include "ralign/tet_mesh.hpp"

namespace ralign {

struct TetTopology {
  // CSR: tetrahedra incident to node v (ascending) are nt_index[nt_offset[v] .. nt_offset[v+1]).
  std::vector<int> nt_offset, nt_index;
  // CSR: neighbours of node v (ascending) in nn_index[nn_offset[v] .. nn_offset[v+1]).
  std::vector<int> nn_offset, nn_index;
  std::vector<std::array<int, 2>> edges;  // unique, first < second, ascending
  // Unique faces, ascending by their sorted vertices; faces[f] is ordered as
  // in face_tets[f][0] (kTetFace of mesh/tet_faces.hpp), so its right-hand
  // normal points out of that tetrahedron.
  std::vector<std::array<int, 3>> faces;
  // The tetrahedra on each face, the lower index first; [1] is -1 on the boundary.
  std::vector<std::array<int, 2>> face_tets;
  std::vector<std::array<int, 4>> tet_faces;  // #T: the face opposite each local vertex
  // Faces of one tetrahedron, ascending: faces[f] points out of the mesh
  // (when its tetrahedra are positively oriented).
  std::vector<int> boundary_faces;
  std::vector<char> is_boundary_node;  // #V, 1 on a boundary face

  int num_nodes() const { return static_cast<int>(nt_offset.size()) - 1; }
  int num_faces() const { return static_cast<int>(faces.size()); }
  int degree(int v) const { return nn_offset[v + 1] - nn_offset[v]; }
  const int* neighbours_begin(int v) const { return nn_index.data() + nn_offset[v]; }
  const int* neighbours_end(int v) const { return nn_index.data() + nn_offset[v + 1]; }
  const int* tets_begin(int v) const { return nt_index.data() + nt_offset[v]; }
  const int* tets_end(int v) const { return nt_index.data() + nt_offset[v + 1]; }
  // True when a and b are joined by a mesh edge (binary search, O(log degree)).
  bool has_edge(int a, int b) const;
};

// The mesh must have passed check_tet_mesh; a face of three or more
// tetrahedra throws MeshError naming it.
TetTopology build_tet_topology(const TetMesh& mesh);

}  // namespace ralign
