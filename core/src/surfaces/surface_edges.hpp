// Face adjacency of a surface triangulation, edge k of a face being the one
// opposite its vertex k (pn_triangle.hpp's numbering), and the grouping of
// face corners around a vertex into fans or smooth sectors.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "ralign/mesh.hpp"

namespace ralign {

struct SurfaceEdges {
  std::vector<std::array<int, 3>> neighbour;       // #F: face across edge k, -1 on the border
  std::vector<std::array<int, 3>> neighbour_edge;  // #F: that face's index for the edge
  // CSR: faces incident to vertex v (ascending) are vf_index[vf_offset[v] .. vf_offset[v+1]).
  std::vector<int> vf_offset, vf_index;
};

// The first and second vertex of edge k of triangle t (from vertex k+1 to k+2).
inline int edge_from(const Triangle& t, int k) { return t[(k + 1) % 3]; }
inline int edge_to(const Triangle& t, int k) { return t[(k + 2) % 3]; }

// The triangulation must have no edge in more than two triangles.
SurfaceEdges build_surface_edges(const Mesh& mesh);

// Groups of face corners (corner 3 f + i is vertex i of face f): two corners
// of one vertex are in a group when their faces share an edge at that vertex
// for which joins(face, edge) holds, and groups are closed under that. With
// every edge joining, a vertex's groups are its fans (one at a manifold
// vertex); without the feature edges, its smooth sectors. Returns each
// corner's group, numbered in the order of the groups' first corners.
std::vector<int> corner_groups(const Mesh& mesh, const SurfaceEdges& edges,
                               const std::function<bool(int face, int edge)>& joins);

}  // namespace ralign
