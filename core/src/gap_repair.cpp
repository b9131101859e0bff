#include "ralign/gap_repair.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

#include "ralign/projection.hpp"

namespace ralign {
namespace {

// Sweeps a gap is given with relaxed epsilon before nodes are forced.
constexpr int kRelaxSweeps = 2;
constexpr int kMaxPath = 6;

// Halves epsilon on the two rings around the gap ends (eps -> 0 after a few).
void relax(Workspace& ws, int a, int b) {
  for (int end : {a, b}) {
    std::vector<int> ring{end};
    for (const int* w = ws.topo->neighbours_begin(end); w != ws.topo->neighbours_end(end); ++w)
      ring.push_back(*w);
    for (int v : ring) {
      for (const int* w = ws.topo->neighbours_begin(v); w != ws.topo->neighbours_end(v); ++w) {
        ws.eps_scale[*w] = ws.eps_scale[*w] < 0.1 ? 0.0 : 0.5 * ws.eps_scale[*w];
        ws.active[*w] = 1;
      }
    }
  }
}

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

// Forces the path's nodes onto the curve between the gap's ends, each in its
// own slice of the key interval, at the minimum of the modified objective.
int force_path(Workspace& ws, int c, int a, int b, const std::vector<int>& path) {
  const Curve& curve = ws.curves[c];
  const double S = curve.num_segments();
  const double ka = curve_key_of(ws, a, c);
  double kb = curve_key_of(ws, b, c);
  if (curve.closed && kb <= ka) kb += S;
  const double step = (kb - ka) / static_cast<double>(path.size() + 1);
  for (size_t i = 0; i < path.size(); ++i) {
    const double mid = ka + step * static_cast<double>(i + 1);
    double lo = mid - 0.5 * step, hi = mid + 0.5 * step;
    if (curve.closed) {
      lo = std::fmod(lo, S);
      hi = std::fmod(hi, S);
    }
    const CurveCandidate p = forced_position(ws, path[i], c, lo, hi);
    if (p.curve < 0) continue;
    const int v = path[i];
    ws.pos[v] = p.x;
    ws.role[v] = NodeRole::Forced;
    ws.place[v] = {c, p.segment, p.t, -1};
    activate_around(ws, v);
  }
  return static_cast<int>(path.size());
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
      ++actions;
      if (n <= kRelaxSweeps) {
        relax(ws, a, b);
        continue;
      }
      const std::vector<int> path = free_path(ws, a, b);
      if (path.empty()) {
        relax(ws, a, b);
        continue;
      }
      state.forced += force_path(ws, c, a, b, path);
    }
  }
  state.age = std::move(age);
  return actions;
}

}  // namespace ralign
