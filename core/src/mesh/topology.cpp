#include "mesh/topology.hpp"

#include <algorithm>

namespace ralign {

bool Topology::has_edge(int a, int b) const {
  return std::binary_search(neighbours_begin(a), neighbours_end(a), b);
}

namespace {

void build_vertex_triangles(const Mesh& mesh, Topology& topo) {
  const int nv = mesh.num_nodes();
  topo.vt_offset.assign(nv + 1, 0);
  for (const Triangle& t : mesh.triangles)
    for (int v : t) ++topo.vt_offset[v + 1];
  for (int v = 0; v < nv; ++v) topo.vt_offset[v + 1] += topo.vt_offset[v];
  topo.vt_index.resize(topo.vt_offset[nv]);
  std::vector<int> fill(topo.vt_offset.begin(), topo.vt_offset.end() - 1);
  for (int f = 0; f < mesh.num_triangles(); ++f)
    for (int v : mesh.triangles[f]) topo.vt_index[fill[v]++] = f;
}

// Neighbours from the triangles around each vertex; an edge seen once is a
// boundary edge.
void build_neighbours(const Mesh& mesh, Topology& topo) {
  const int nv = mesh.num_nodes();
  topo.vv_offset.assign(nv + 1, 0);
  topo.is_boundary_node.assign(nv, 0);
  std::vector<int> ring;
  std::vector<std::vector<int>> rings(nv);
  for (int v = 0; v < nv; ++v) {
    ring.clear();
    for (const int* f = topo.triangles_begin(v); f != topo.triangles_end(v); ++f)
      for (int w : mesh.triangles[*f])
        if (w != v) ring.push_back(w);
    std::sort(ring.begin(), ring.end());
    // Interior edges appear twice in the ring, boundary edges once.
    std::vector<int>& unique = rings[v];
    for (size_t i = 0; i < ring.size();) {
      size_t j = i;
      while (j < ring.size() && ring[j] == ring[i]) ++j;
      unique.push_back(ring[i]);
      if (j - i == 1) topo.is_boundary_node[v] = 1;
      i = j;
    }
    topo.vv_offset[v + 1] = topo.vv_offset[v] + static_cast<int>(unique.size());
  }
  topo.vv_index.reserve(topo.vv_offset[nv]);
  for (int v = 0; v < nv; ++v) {
    topo.vv_index.insert(topo.vv_index.end(), rings[v].begin(), rings[v].end());
    for (int w : rings[v])
      if (v < w) topo.edges.push_back({v, w});
  }
}

void build_boundary_edges(const Mesh& mesh, Topology& topo) {
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Triangle& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      int shared = 0;
      for (const int* g = topo.triangles_begin(a); g != topo.triangles_end(a); ++g) {
        const Triangle& u = mesh.triangles[*g];
        shared += std::count(u.begin(), u.end(), b) > 0;
      }
      if (shared == 1) topo.boundary_edges.push_back({a, b});
    }
  }
}

}  // namespace

Topology build_topology(const Mesh& mesh) {
  Topology topo;
  build_vertex_triangles(mesh, topo);
  build_neighbours(mesh, topo);
  build_boundary_edges(mesh, topo);
  return topo;
}

}  // namespace ralign
