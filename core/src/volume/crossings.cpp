#include "volume/crossings.hpp"

#include <algorithm>

namespace ralign {

std::vector<signed char> current_sides(const VolumeProblem& p, const VolumeState& s, int k) {
  std::vector<signed char> side(p.num_nodes(), 0);
  for (int v : p.band) {
    if (s.on_surface(v) && s.place[v].surface == k) continue;
    bool near = false;
    for (const NodeSide& n : p.sides[v]) near |= n.surface == k;
    if (near) side[v] = p.surfaces[k].signed_distance(s.x[v]) < 0 ? -1 : 1;
  }
  return side;
}

std::vector<std::pair<int, int>> crossing_edges(const VolumeProblem& p,
                                                const std::vector<signed char>& side) {
  std::vector<std::pair<int, int>> out;
  for (int a : p.band) {
    if (side[a] == 0) continue;
    for (const int* b = p.ref.topo.neighbours_begin(a); b != p.ref.topo.neighbours_end(a); ++b)
      if (*b > a && side[*b] == -side[a]) out.push_back({a, *b});
  }
  return out;
}

std::vector<int> crossing_tets(const VolumeProblem& p, const std::vector<signed char>& side) {
  std::vector<int> out;
  for (const auto& [a, b] : crossing_edges(p, side))
    for (const int* t = p.ref.topo.tets_begin(a); t != p.ref.topo.tets_end(a); ++t) {
      const Tet& q = p.ref.mesh.tets[*t];
      if (std::find(q.begin(), q.end(), b) != q.end()) out.push_back(*t);
    }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace ralign
