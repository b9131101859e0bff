#include "surfaces/surface_edges.hpp"

#include <algorithm>
#include <numeric>

namespace ralign {
namespace {

struct DirectedEdge {
  int lo, hi, code;  // vertices ascending, 3 f + k
  bool operator<(const DirectedEdge& o) const {
    return lo != o.lo ? lo < o.lo : hi != o.hi ? hi < o.hi : code < o.code;
  }
};

int find(std::vector<int>& parent, int a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}

void unite(std::vector<int>& parent, int a, int b) {
  a = find(parent, a), b = find(parent, b);
  if (a != b) parent[std::max(a, b)] = std::min(a, b);
}

int corner_of(const Triangle& t, int v) { return t[0] == v ? 0 : t[1] == v ? 1 : 2; }

}  // namespace

SurfaceEdges build_surface_edges(const Mesh& mesh) {
  const int nf = mesh.num_triangles();
  SurfaceEdges e;
  e.neighbour.assign(nf, {-1, -1, -1});
  e.neighbour_edge.assign(nf, {-1, -1, -1});
  std::vector<DirectedEdge> all;
  all.reserve(3 * nf);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = edge_from(mesh.triangles[f], k), b = edge_to(mesh.triangles[f], k);
      all.push_back({std::min(a, b), std::max(a, b), 3 * f + k});
    }
  }
  std::sort(all.begin(), all.end());
  for (size_t i = 0; i + 1 < all.size(); ++i) {
    if (all[i].lo != all[i + 1].lo || all[i].hi != all[i + 1].hi) continue;
    const int p = all[i].code, q = all[i + 1].code;
    e.neighbour[p / 3][p % 3] = q / 3;
    e.neighbour_edge[p / 3][p % 3] = q % 3;
    e.neighbour[q / 3][q % 3] = p / 3;
    e.neighbour_edge[q / 3][q % 3] = p % 3;
  }
  e.vf_offset.assign(mesh.num_nodes() + 1, 0);
  for (const Triangle& t : mesh.triangles)
    for (int v : t) ++e.vf_offset[v + 1];
  std::partial_sum(e.vf_offset.begin(), e.vf_offset.end(), e.vf_offset.begin());
  e.vf_index.resize(e.vf_offset.back());
  std::vector<int> fill(e.vf_offset.begin(), e.vf_offset.end() - 1);
  for (int f = 0; f < nf; ++f)
    for (int v : mesh.triangles[f]) e.vf_index[fill[v]++] = f;
  return e;
}

std::vector<int> corner_groups(const Mesh& mesh, const SurfaceEdges& edges,
                               const std::function<bool(int face, int edge)>& joins) {
  const int nf = mesh.num_triangles();
  std::vector<int> parent(3 * nf);
  std::iota(parent.begin(), parent.end(), 0);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int g = edges.neighbour[f][k];
      if (g < f || !joins(f, k)) continue;
      for (int v : {edge_from(mesh.triangles[f], k), edge_to(mesh.triangles[f], k)})
        unite(parent, 3 * f + corner_of(mesh.triangles[f], v),
              3 * g + corner_of(mesh.triangles[g], v));
    }
  }
  std::vector<int> group(3 * nf, -1), id_of_root(3 * nf, -1);
  int next = 0;
  for (int c = 0; c < 3 * nf; ++c) {
    const int r = find(parent, c);
    if (id_of_root[r] < 0) id_of_root[r] = next++;
    group[c] = id_of_root[r];
  }
  return group;
}

}  // namespace ralign
