#include "sweep/wall_nodes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ralign {

int assign_wall_nodes(const Problem& p, MeshState& s) {
  for (int v : p.start_curve_nodes)  // last step's runs: free again, assigned below
    if (s.role[v] == NodeRole::OnWall) {
      s.role[v] = rest_role(p.ref, p.options, v);
      s.place[v] = {};
    }
  const bool any = std::any_of(p.curves.begin(), p.curves.end(),
                               [](const Curve& c) { return !c.wall_runs.empty(); });
  if (!any) return 0;
  int assigned = 0;
  std::vector<SegmentRef> near;
  for (int v = 0; v < s.num_nodes(); ++v) {
    if (!p.topo().is_boundary_node[v] || s.role[v] == NodeRole::Pinned) continue;
    const double reach = p.tuning().wall_tolerance * p.size(v);
    Box2 box;
    box.extend(s.pos[v] - Vec2(reach, reach));
    box.extend(s.pos[v] + Vec2(reach, reach));
    p.index.query(box, near);
    for (const SegmentRef& r : near) {
      const Curve& c = p.curves[r.curve];
      if (c.wall_runs.empty()) continue;
      const CubicSegment& seg = c.segments[r.segment];
      const double t = seg.closest_t(s.pos[v]);
      if ((seg.eval(t) - s.pos[v]).norm() > reach) continue;
      const double key = r.segment + t;
      const bool in_run = std::any_of(c.wall_runs.begin(), c.wall_runs.end(), [&](const auto& w) {
        return key >= w.first && key <= w.second;
      });
      if (!in_run) continue;
      s.role[v] = NodeRole::OnWall;
      s.place[v] = {r.curve, r.segment, std::min(t, 1.0 - 1e-9), -1};
      s.touch(v);  // listed among the nodes that may be on a curve
      ++assigned;
      break;
    }
  }
  return assigned;
}

}  // namespace ralign
