#include "ralign/gap_repair.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

#include "ralign/projection.hpp"

namespace ralign {
namespace {

// Sweeps a gap is given targeted projections with a relaxed epsilon
// before a node is forced; epsilon is halved each sweep down to a floor.
constexpr int kRelaxSweeps = 3;
constexpr int kMaxPath = 6;
constexpr double kMinEpsScale = 0.1;

// Shortest path a -> b through free nodes; the intermediate nodes, empty if none.
std::vector<int> free_path(const Workspace& ws, int a, int b) {
  std::vector<int> parent(ws.num_nodes(), -2), depth(ws.num_nodes(), 0);
  std::queue<int> todo;
  todo.push(a);
  parent[a] = -1;
  while (!todo.empty()) {
    const int v = todo.front();
    todo.pop();
    if (depth[v] >= kMaxPath) continue;
    for (const int* w = ws.topo->neighbours_begin(v); w != ws.topo->neighbours_end(v); ++w) {
      if (parent[*w] != -2) continue;
      if (*w == b) {
        std::vector<int> path;
        for (int u = v; u != a; u = parent[u]) path.push_back(u);
        std::reverse(path.begin(), path.end());
        return path;
      }
      if (ws.role[*w] != NodeRole::Free) continue;
      parent[*w] = v;
      depth[*w] = depth[v] + 1;
      todo.push(*w);
    }
  }
  return {};
}

// The key interval of slice i of n between the gap's ends.
std::pair<double, double> slice(const Workspace& ws, int c, int a, int b, int i, int n) {
  const Curve& curve = ws.curves[c];
  const double S = curve.num_segments();
  const double ka = curve_key_of(ws, a, c);
  double kb = curve_key_of(ws, b, c);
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
bool targeted_projection(Workspace& ws, int c, int a, int b, const std::vector<int>& path,
                         double scale) {
  LocalMesh local;
  bool any = false;
  const int n = static_cast<int>(path.size());
  for (int i = 0; i < n; ++i) {
    const int v = path[i];
    gather_local(ws, v, local);
    const auto [lo, hi] = slice(ws, c, a, b, i, n);
    const double eps = ws.options.epsilon * scale * sigma_scale(local, ws.pos[v]);
    CurveCandidate p;
    if (!over_plane(ws, v) || !best_in_interval(ws, v, local, c, lo, hi, eps, p)) continue;
    if (!move_node(ws, v, p.x)) continue;
    ws.role[v] = NodeRole::OnCurve;
    ws.place[v] = {c, p.segment, p.t, -1};
    ws.eps_scale[v] = std::min(ws.eps_scale[v], scale);
    activate_around(ws, v);
    any = true;
  }
  return any;
}

// Section 4.3, last remedy: the first node of the path is forced onto the
// gap at the minimum of the modified objective, and held there while its
// neighbours untangle.
void force_first(Workspace& ws, int c, int a, int b, const std::vector<int>& path) {
  const int v = path.front();
  const auto [lo, hi] = slice(ws, c, a, b, 0, static_cast<int>(path.size()));
  const CurveCandidate p = forced_position(ws, v, c, lo, hi);
  if (p.curve < 0 || !over_plane(ws, v) || !move_node(ws, v, p.x)) return;
  ws.role[v] = NodeRole::Forced;
  ws.place[v] = {c, p.segment, p.t, -1};
  ws.eps_scale[v] = kMinEpsScale;  // once untangled it must not be extracted at once
  activate_around(ws, v);
}

}  // namespace

int repair_gaps(Workspace& ws, const std::vector<CurveReport>& reports, GapRepair& state) {
  std::map<std::pair<int, int>, int> age;
  int actions = 0;
  for (int c = 0; c < static_cast<int>(reports.size()); ++c) {
    for (const CurveGap& g : reports[c].gaps) {
      const int a = g.from_node, b = g.to_node;
      if (a < 0 || b < 0) continue;  // an uncovered open end: pin_points retries it
      const int n = state.age[{a, b}] + 1;
      age[{a, b}] = n;
      const std::vector<int> path = free_path(ws, a, b);
      if (path.empty()) continue;
      ++actions;
      const double scale = std::max(kMinEpsScale, std::pow(0.5, n));
      if (n <= kRelaxSweeps && targeted_projection(ws, c, a, b, path, scale)) continue;
      if (n > kRelaxSweeps) {
        force_first(ws, c, a, b, path);
        ++state.forced;
      }
    }
  }
  state.age = std::move(age);
  return actions;
}

}  // namespace ralign
