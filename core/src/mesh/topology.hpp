// Adjacency of a triangle mesh, built once: vertex -> triangles,
// vertex -> neighbour vertices, unique edges, boundary nodes and edges.
#pragma once

#include <array>
#include <vector>

#include "ralign/mesh.hpp"

namespace ralign {

struct Topology {
  // CSR: triangles incident to node v are vt_index[vt_offset[v] .. vt_offset[v+1]).
  std::vector<int> vt_offset, vt_index;
  // CSR: neighbours of node v (sorted ascending) in vv_index[vv_offset[v] .. vv_offset[v+1]).
  std::vector<int> vv_offset, vv_index;
  std::vector<std::array<int, 2>> edges;           // unique, first < second
  std::vector<std::array<int, 2>> boundary_edges;  // oriented as in their triangle
  std::vector<char> is_boundary_node;              // #V, 1 on the boundary

  int num_nodes() const { return static_cast<int>(vt_offset.size()) - 1; }
  int degree(int v) const { return vv_offset[v + 1] - vv_offset[v]; }
  const int* neighbours_begin(int v) const { return vv_index.data() + vv_offset[v]; }
  const int* neighbours_end(int v) const { return vv_index.data() + vv_offset[v + 1]; }
  const int* triangles_begin(int v) const { return vt_index.data() + vt_offset[v]; }
  const int* triangles_end(int v) const { return vt_index.data() + vt_offset[v + 1]; }
  // True when a and b are joined by a mesh edge (binary search, O(log degree)).
  bool has_edge(int a, int b) const;
};

Topology build_topology(const Mesh& mesh);

}  // namespace ralign
