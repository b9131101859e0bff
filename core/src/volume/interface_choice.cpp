#include "volume/interface_choice.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace ralign {
namespace {

constexpr signed char kFar = 2;

struct Cover {
  const VolumeProblem& p;
  std::vector<double> cost;       // #V: (distance / size)^2, infinite off the band
  std::vector<signed char> sign;  // #V: -1, +1, or kFar
  std::vector<char> chosen;       // #V

  bool crosses(int a, int b) const {
    return sign[a] != kFar && sign[b] != kFar && sign[a] == -sign[b];
  }
  // Whether every crossing edge of u has its other node chosen.
  bool covered_without(int u) const {
    for (const int* w = p.ref.topo.neighbours_begin(u); w != p.ref.topo.neighbours_end(u); ++w)
      if (crosses(u, *w) && !chosen[*w]) return false;
    return true;
  }
  bool full(int t) const {
    for (int v : p.ref.mesh.tets[t])
      if (!chosen[v]) return false;
    return true;
  }
  void look_around(int v, std::set<int>& look) const {
    for (const int* t = p.ref.topo.tets_begin(v); t != p.ref.topo.tets_end(v); ++t) look.insert(*t);
  }
};

Cover initial_cover(const VolumeProblem& p, int k) {
  Cover c{p, std::vector<double>(p.num_nodes(), INFINITY),
          std::vector<signed char>(p.num_nodes(), kFar), std::vector<char>(p.num_nodes(), 0)};
  for (int v : p.band)
    for (const NodeSide& side : p.sides[v])
      if (side.surface == k) {
        const double r = side.distance / p.size(v);
        c.cost[v] = r * r;
        c.sign[v] = side.distance < 0 ? -1 : 1;
      }
  // Crossing edges, cheapest end first; each covered by its cheaper end.
  std::vector<std::pair<double, std::pair<int, int>>> edges;
  for (int a : p.band)
    for (const int* b = p.ref.topo.neighbours_begin(a); b != p.ref.topo.neighbours_end(a); ++b)
      if (*b > a && c.crosses(a, *b)) edges.push_back({std::min(c.cost[a], c.cost[*b]), {a, *b}});
  std::sort(edges.begin(), edges.end());
  std::vector<int> chosen;
  for (const auto& [cost, e] : edges) {
    const auto [a, b] = e;
    if (c.chosen[a] || c.chosen[b]) continue;
    const int v = c.cost[a] <= c.cost[b] ? a : b;
    c.chosen[v] = 1;
    chosen.push_back(v);
  }
  // A node whose crossing edges its neighbours cover need not move: let go,
  // the farthest first.
  std::sort(chosen.begin(), chosen.end(), [&](int a, int b) {
    return c.cost[a] > c.cost[b] || (c.cost[a] == c.cost[b] && a < b);
  });
  for (int v : chosen)
    if (c.covered_without(v)) c.chosen[v] = 0;
  return c;
}

// The full tetrahedra around the nodes of `nodes`.
int full_around(const Cover& c, const std::vector<int>& nodes) {
  std::vector<int> tets;
  for (int v : nodes)
    for (const int* t = c.p.ref.topo.tets_begin(v); t != c.p.ref.topo.tets_end(v); ++t)
      tets.push_back(*t);
  std::sort(tets.begin(), tets.end());
  tets.erase(std::unique(tets.begin(), tets.end()), tets.end());
  int n = 0;
  for (int t : tets) n += c.full(t);
  return n;
}

// Letting go of u, its uncovered crossing neighbours chosen instead.
struct Swap {
  int u = -1;
  std::vector<int> take;
  int gain = 0;  // full tetrahedra fewer
  double cost = 0;
};

Swap swap_of(Cover& c, int u) {
  Swap s{u, {}, 0, 0};
  for (const int* w = c.p.ref.topo.neighbours_begin(u); w != c.p.ref.topo.neighbours_end(u); ++w)
    if (c.crosses(u, *w) && !c.chosen[*w]) s.take.push_back(*w);
  std::vector<int> touched = s.take;
  touched.push_back(u);
  const int before = full_around(c, touched);
  c.chosen[u] = 0;
  for (int w : s.take) c.chosen[w] = 1, s.cost += c.cost[w];
  s.gain = before - full_around(c, touched);
  c.chosen[u] = 1;  // put back
  for (int w : s.take) c.chosen[w] = 0;
  return s;
}

// The full tetrahedra containing one of `nodes`.
std::vector<int> full_tets_at(const Cover& c, const std::vector<int>& nodes) {
  std::vector<int> out;
  for (int v : nodes)
    for (const int* t = c.p.ref.topo.tets_begin(v); t != c.p.ref.topo.tets_end(v); ++t)
      if (c.full(*t)) out.push_back(*t);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// The best single swap within the full tetrahedron t, none of `keep` let go.
Swap best_swap(Cover& c, int t, const std::vector<int>& keep) {
  Swap best;
  for (int u : c.p.ref.mesh.tets[t]) {
    if (std::find(keep.begin(), keep.end(), u) != keep.end()) continue;
    const Swap s = swap_of(c, u);
    if (best.u < 0 || s.gain > best.gain || (s.gain == best.gain && s.cost < best.cost)) best = s;
  }
  return best;
}

// A mend tried: the swap of one node of a full tetrahedron, then in each
// tetrahedron that swap fills the best swap there that lowers the count by
// itself. `nodes` are the ones changed, with their values before.
struct Mend {
  std::vector<std::pair<int, char>> before;
  double cost = 0;
  void set(Cover& c, int v, char x) {
    before.push_back({v, c.chosen[v]});
    c.chosen[v] = x;
  }
  void apply(Cover& c, const Swap& s) {
    set(c, s.u, 0);
    for (int w : s.take) set(c, w, 1);
    cost += s.cost;
  }
  void undo(Cover& c) const {
    for (auto it = before.rbegin(); it != before.rend(); ++it) c.chosen[it->first] = it->second;
  }
  std::vector<int> nodes() const {
    std::vector<int> out;
    for (const auto& [v, x] : before) out.push_back(v);
    return out;
  }
};

Mend try_mend(Cover& c, int u) {
  Mend m;
  const Swap first = swap_of(c, u);
  m.apply(c, first);
  const std::vector<int> keep = first.take;
  for (int f : full_tets_at(c, first.take)) {
    if (!c.full(f)) continue;
    const Swap second = best_swap(c, f, keep);
    if (second.u >= 0 && second.gain > 0) m.apply(c, second);
  }
  return m;
}

// Mends the full tetrahedron t with the try_mend of one of its nodes that
// leaves the fewest full tetrahedra around (the cheapest of those), when
// that is fewer than now. full(t) depends on t's own nodes only, so the
// count around the nodes changed is the whole change: each mend lowers the
// count and mending ends.
void mend(Cover& c, int t, std::set<int>& look) {
  int best_u = -1, best_gain = 0;
  double best_cost = INFINITY;
  for (int u : c.p.ref.mesh.tets[t]) {
    const Mend m = try_mend(c, u);
    const std::vector<int> nodes = m.nodes();
    const int after = full_around(c, nodes);
    m.undo(c);
    const int gain = full_around(c, nodes) - after;
    if (gain > best_gain || (gain == best_gain && gain > 0 && m.cost < best_cost))
      best_u = u, best_gain = gain, best_cost = m.cost;
  }
  if (best_u < 0) return;
  for (const auto& [v, x] : try_mend(c, best_u).before)
    if (c.chosen[v]) c.look_around(v, look);
}

}  // namespace

InterfaceChoice choose_interface(const VolumeProblem& p, int k) {
  Cover c = initial_cover(p, k);
  std::set<int> look;
  for (int v : p.band)
    if (c.chosen[v]) c.look_around(v, look);
  while (!look.empty()) {
    const int t = *look.begin();
    look.erase(look.begin());
    if (c.full(t)) mend(c, t, look);
  }
  InterfaceChoice out;
  out.side = c.sign;
  for (int v = 0; v < p.num_nodes(); ++v)
    if (c.chosen[v]) {
      out.side[v] = 0;
      out.nodes.push_back(v);
    }
  return out;
}

}  // namespace ralign
