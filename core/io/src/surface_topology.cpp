#include "surface_topology.hpp"

#include <queue>
#include <unordered_map>

namespace ralign::io::detail {

namespace {

std::vector<std::array<int, 3>> neighbours(const Mesh& s) {
  std::unordered_map<std::uint64_t, std::array<int, 2>> owners;
  owners.reserve(2 * s.triangles.size());
  for (int f = 0; f < s.num_triangles(); ++f) {
    const Triangle& t = s.triangles[f];
    for (int j = 0; j < 3; ++j) {
      auto [it, inserted] =
          owners.emplace(edge_key(t[j], t[(j + 1) % 3]), std::array<int, 2>{f, -1});
      if (!inserted) it->second[1] = f;
    }
  }
  std::vector<std::array<int, 3>> nb(s.triangles.size(), {-1, -1, -1});
  for (int f = 0; f < s.num_triangles(); ++f) {
    const Triangle& t = s.triangles[f];
    for (int j = 0; j < 3; ++j) {
      const auto& o = owners[edge_key(t[j], t[(j + 1) % 3])];
      nb[f][j] = o[0] == f ? o[1] : o[0];
    }
  }
  return nb;
}

}  // namespace

SurfaceTopology surface_topology(const Mesh& s) {
  SurfaceTopology topo;
  topo.neighbour = neighbours(s);
  topo.component.assign(s.triangles.size(), -1);
  topo.flip.assign(s.triangles.size(), 0);
  for (int seed = 0; seed < s.num_triangles(); ++seed) {
    if (topo.component[seed] >= 0) continue;
    const int c = static_cast<int>(topo.closed.size());
    topo.closed.push_back(1);
    std::queue<int> todo;
    todo.push(seed);
    topo.component[seed] = c;
    while (!todo.empty()) {
      const int f = todo.front();
      todo.pop();
      const Triangle& t = s.triangles[f];
      for (int j = 0; j < 3; ++j) {
        const int g = topo.neighbour[f][j];
        if (g < 0) topo.closed[c] = 0;
        if (g < 0 || topo.component[g] >= 0) continue;
        // f runs (a, b) once its own flip is applied; g must run (b, a).
        int a = t[j], b = t[(j + 1) % 3];
        if (topo.flip[f]) std::swap(a, b);
        topo.component[g] = c;
        topo.flip[g] = traverses(s.triangles[g], a, b);
        todo.push(g);
      }
    }
  }
  return topo;
}

}  // namespace ralign::io::detail
