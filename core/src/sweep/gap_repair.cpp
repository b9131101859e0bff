#include "sweep/gap_repair.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

#include "sweep/projection.hpp"

namespace ralign {
namespace {

// Shortest path a -> b through free nodes (at most max_path long); the
// intermediate nodes, empty if none.
std::vector<int> free_path(const Problem& p, const MeshState& s, int a, int b) {
  const int max_path = p.tuning().gaps.max_path;
  std::vector<int> parent(s.num_nodes(), -2), depth(s.num_nodes(), 0);
  std::queue<int> todo;
  todo.push(a);
  parent[a] = -1;
  while (!todo.empty()) {
    const int v = todo.front();
    todo.pop();
    if (depth[v] >= max_path) continue;
    for (const int* w = p.topo().neighbours_begin(v); w != p.topo().neighbours_end(v); ++w) {
      if (parent[*w] != -2) continue;
      if (*w == b) {
        std::vector<int> path;
        for (int u = v; u != a; u = parent[u]) path.push_back(u);
        std::reverse(path.begin(), path.end());
        return path;
      }
      if (s.role[*w] != NodeRole::Free) continue;
      parent[*w] = v;
      depth[*w] = depth[v] + 1;
      todo.push(*w);
    }
  }
  return {};
}

// The key interval of slice i of n between the gap's ends.
std::pair<double, double> slice(const Problem& p, const MeshState& s, int c, int a, int b, int i,
                                int n) {
  const Curve& curve = p.curves[c];
  const double S = curve.num_segments();
  const double ka = curve_key_of(s, a, c);
  double kb = curve_key_of(s, b, c);
  if (curve.closed && kb <= ka) kb += S;
  const double step = (kb - ka) / (n + 1);
  double lo = ka + step * (i + 0.5), hi = ka + step * (i + 1.5);
  if (n == 1) lo = ka, hi = kb;
  if (curve.closed) {
    lo = std::fmod(lo, S);
    hi = std::fmod(hi, S);
  }
  return {lo, hi};
}

// Section 4.3, first remedy: a smaller epsilon for the nodes that would
// close the gap, each looked for only inside the gap.
bool targeted_projection(const Problem& p, MeshState& s, Schedule& sched, int c, int a, int b,
                         const std::vector<int>& path, double scale) {
  LocalMesh local;
  bool any = false;
  const int n = static_cast<int>(path.size());
  for (int i = 0; i < n; ++i) {
    const int v = path[i];
    p.geometry.local_mesh(s, v, local);
    const auto [lo, hi] = slice(p, s, c, a, b, i, n);
    const double eps = p.options.epsilon * scale * sigma_scale(local, s.pos[v]);
    CurveCandidate q;
    if (!p.geometry.faces_curve_plane(s, v) || !best_in_interval(p, s, v, local, c, lo, hi, eps, q))
      continue;
    if (!p.geometry.place(s, v, q.x)) continue;
    s.role[v] = NodeRole::OnCurve;
    s.place[v] = {c, q.segment, q.t, -1};
    sched.eps_scale[v] = std::min(sched.eps_scale[v], scale);
    sched.activate_around(p.topo(), v);
    any = true;
  }
  return any;
}

// Section 4.3, last remedy: the first node of the path is forced onto the
// gap at the minimum of the modified objective, and held there while its
// neighbours untangle. False when it cannot be placed there (its star is
// not seen in the curves' plane, or the place has no lift).
bool force_first(const Problem& p, MeshState& s, Schedule& sched, int c, int a, int b,
                 const std::vector<int>& path) {
  const int v = path.front();
  const auto [lo, hi] = slice(p, s, c, a, b, 0, static_cast<int>(path.size()));
  const CurveCandidate q = forced_position(p, s, v, c, lo, hi);
  if (q.curve < 0 || !p.geometry.faces_curve_plane(s, v) || !p.geometry.place(s, v, q.x))
    return false;
  s.role[v] = NodeRole::Forced;
  s.place[v] = {c, q.segment, q.t, -1};
  // Once untangled it must not be extracted at once.
  sched.eps_scale[v] = p.tuning().gaps.min_eps_scale;
  sched.activate_around(p.topo(), v);
  return true;
}

}  // namespace

int repair_gaps(const Problem& p, MeshState& s, Schedule& sched,
                const std::vector<CurveReport>& reports, GapRepair& state) {
  const Tuning::Gaps& t = p.tuning().gaps;
  std::map<std::pair<int, int>, int> age;
  int actions = 0;
  for (int c = 0; c < static_cast<int>(reports.size()); ++c) {
    for (const CurveGap& g : reports[c].gaps) {
      const int a = g.from_node, b = g.to_node;
      if (a < 0 || b < 0) continue;  // an uncovered open end: pin_points retries it
      const int n = state.age[{a, b}] + 1;
      age[{a, b}] = n;
      const std::vector<int> path = free_path(p, s, a, b);
      if (path.empty()) continue;
      ++actions;
      // epsilon is halved each sweep the gap persists, down to a floor.
      const double scale = std::max(t.min_eps_scale, std::pow(0.5, n));
      if (n <= t.relax_sweeps && targeted_projection(p, s, sched, c, a, b, path, scale)) continue;
      if (n > t.relax_sweeps && force_first(p, s, sched, c, a, b, path)) ++state.forced;
    }
  }
  state.age = std::move(age);
  return actions;
}

}  // namespace ralign
