#include "mesh/tet_topology.hpp"

#include <algorithm>
#include <sstream>

#include "mesh/tet_faces.hpp"
#include "ralign/errors.hpp"

namespace ralign {

bool TetTopology::has_edge(int a, int b) const {
  return std::binary_search(neighbours_begin(a), neighbours_end(a), b);
}

namespace {

void build_node_tets(const TetMesh& mesh, TetTopology& topo) {
  const int nv = mesh.num_nodes();
  topo.nt_offset.assign(nv + 1, 0);
  for (const Tet& t : mesh.tets)
    for (int v : t) ++topo.nt_offset[v + 1];
  for (int v = 0; v < nv; ++v) topo.nt_offset[v + 1] += topo.nt_offset[v];
  topo.nt_index.resize(topo.nt_offset[nv]);
  std::vector<int> fill(topo.nt_offset.begin(), topo.nt_offset.end() - 1);
  for (int t = 0; t < mesh.num_tets(); ++t)
    for (int v : mesh.tets[t]) topo.nt_index[fill[v]++] = t;
}

// Neighbours of each node from the tetrahedra around it; the unique edges
// are the pairs with v < w, so they come out ascending.
void build_neighbours(const TetMesh& mesh, TetTopology& topo) {
  const int nv = mesh.num_nodes();
  topo.nn_offset.assign(nv + 1, 0);
  std::vector<int> ring;
  for (int v = 0; v < nv; ++v) {
    ring.clear();
    for (const int* t = topo.tets_begin(v); t != topo.tets_end(v); ++t)
      for (int w : mesh.tets[*t])
        if (w != v) ring.push_back(w);
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    topo.nn_index.insert(topo.nn_index.end(), ring.begin(), ring.end());
    topo.nn_offset[v + 1] = static_cast<int>(topo.nn_index.size());
    for (int w : ring)
      if (v < w) topo.edges.push_back({v, w});
  }
}

void build_faces(const TetMesh& mesh, TetTopology& topo) {
  const std::vector<FaceUse> uses = sorted_face_uses(mesh.tets);
  topo.tet_faces.assign(mesh.tets.size(), {-1, -1, -1, -1});
  topo.is_boundary_node.assign(mesh.nodes.size(), 0);
  for (size_t i = 0; i < uses.size();) {
    size_t j = i + 1;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    if (j - i > 2) {
      const FaceKey& f = uses[i].key;
      std::ostringstream s;
      s << "tetrahedron " << uses[i + 2].code / 4 << ": face (" << f[0] << ", " << f[1] << ", "
        << f[2] << ") is shared by more than two tetrahedra (non-manifold)";
      throw MeshError(s.str());
    }
    const int f = topo.num_faces();
    const int first = uses[i].code;
    topo.faces.push_back(oriented_face(mesh.tets[first / 4], first % 4));
    topo.face_tets.push_back({first / 4, j - i == 2 ? uses[i + 1].code / 4 : -1});
    for (size_t u = i; u < j; ++u) topo.tet_faces[uses[u].code / 4][uses[u].code % 4] = f;
    if (j - i == 1) {
      topo.boundary_faces.push_back(f);
      for (int v : topo.faces.back()) topo.is_boundary_node[v] = 1;
    }
    i = j;
  }
}

}  // namespace

TetTopology build_tet_topology(const TetMesh& mesh) {
  TetTopology topo;
  build_node_tets(mesh, topo);
  build_neighbours(mesh, topo);
  build_faces(mesh, topo);
  return topo;
}

}  // namespace ralign
