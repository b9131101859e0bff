#include "ralign/warm_start.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "ralign/prescribed_points.hpp"

namespace ralign {
namespace {

// (segment, t) of the point at arc-length fraction f of a curve.
CurvePlace at_fraction(const Curve& c, int ci, double f) {
  const double target = std::clamp(f, 0.0, 1.0) * c.length();
  const auto it = std::upper_bound(c.arc_start.begin(), c.arc_start.end(), target);
  const int s = std::clamp(static_cast<int>(it - c.arc_start.begin()) - 1, 0, c.num_segments() - 1);
  double lo = 0, hi = 1;  // bisection on the segment's arc length
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (lo + hi);
    (c.arc(s, mid) < target ? lo : hi) = mid;
  }
  return {ci, s, std::min(0.5 * (lo + hi), 1.0 - 1e-9), -1};
}

// The new place of an on-curve node whose curve moved.
bool carry_place(const Curve& old_c, const Curve& new_c, int ci, CurvePlace& p) {
  if (p.point >= 0) {
    if (std::binary_search(new_c.pinned.begin(), new_c.pinned.end(), p.point) &&
        p.point < static_cast<int>(new_c.points.size())) {
      p = point_place(new_c, ci, p.point);
      return true;
    }
    p.point = -1;  // no longer pinned: slide on
  }
  if (old_c.num_segments() == new_c.num_segments() && old_c.closed == new_c.closed) {
    p.curve = ci;
    return true;
  }
  p = at_fraction(new_c, ci, old_c.arc(p.segment, p.t) / old_c.length());
  return true;
}

Vec2 place_point(const Curve& c, const CurvePlace& p) { return c.segments[p.segment].eval(p.t); }

// Rings of free nodes around the moved nodes, up to `rings` deep.
std::vector<int> band(const Workspace& ws, const std::vector<int>& seeds, int rings,
                      std::vector<int>& depth) {
  depth.assign(ws.num_nodes(), -1);
  std::vector<int> frontier = seeds, all;
  for (int v : seeds) depth[v] = 0;
  for (int r = 1; r <= rings; ++r) {
    std::vector<int> next;
    for (int v : frontier)
      for (const int* w = ws.topo->neighbours_begin(v); w != ws.topo->neighbours_end(v); ++w)
        if (depth[*w] < 0 && ws.movable(*w) && !ws.on_curve(*w)) {
          depth[*w] = r;
          next.push_back(*w);
          all.push_back(*w);
        }
    frontier = std::move(next);
  }
  return all;
}

// Harmonic-like spreading of the curve nodes' displacement over the band
// (Jacobi on the graph Laplacian, zero at the band's outer edge), so a
// motion of many element sizes does not tangle the mesh at once.
void spread(Workspace& ws, const std::vector<int>& free_band, const std::vector<int>& depth,
            std::vector<Vec2>& disp, int iterations) {
  std::vector<Vec2> next(disp);
  for (int it = 0; it < iterations; ++it) {
    for (int v : free_band) {
      Vec2 sum = Vec2::Zero();
      int n = 0;
      for (const int* w = ws.topo->neighbours_begin(v); w != ws.topo->neighbours_end(v); ++w) {
        sum += depth[*w] >= 0 ? disp[*w] : Vec2::Zero();
        ++n;
      }
      next[v] = n ? Vec2(sum / n) : Vec2::Zero();
    }
    for (int v : free_band) disp[v] = next[v];
  }
  for (int v : free_band) ws.pos[v] += disp[v];
}

}  // namespace

int carry_to_moved_curves(Workspace& ws, const std::vector<Curve>& old_curves) {
  std::map<std::string, int> by_id;
  for (int c = 0; c < static_cast<int>(ws.curves.size()); ++c) by_id[ws.curves[c].id] = c;
  std::vector<Vec2> disp(ws.num_nodes(), Vec2::Zero());
  std::vector<int> moved;
  double max_move = 0;
  for (int v = 0; v < ws.num_nodes(); ++v) {
    if (!ws.on_curve(v)) continue;
    const auto it = by_id.find(old_curves[ws.place[v].curve].id);
    if (it == by_id.end()) {  // its curve was removed
      ws.role[v] = NodeRole::Free;
      ws.place[v] = {};
      moved.push_back(v);
      continue;
    }
    const Curve& nc = ws.curves[it->second];
    carry_place(old_curves[ws.place[v].curve], nc, it->second, ws.place[v]);
    ws.role[v] = ws.place[v].point >= 0 ? NodeRole::Pinned : NodeRole::OnCurve;
    disp[v] = place_point(nc, ws.place[v]) - ws.pos[v];
    ws.pos[v] += disp[v];
    max_move = std::max(max_move, disp[v].norm() / ws.size[v]);
    moved.push_back(v);
  }
  std::vector<std::pair<int, CurvePlace>> extra;
  for (auto [v, p] : ws.extra_places) {
    const auto it = by_id.find(old_curves[p.curve].id);
    if (it == by_id.end() || p.point < 0) continue;
    if (carry_place(old_curves[p.curve], ws.curves[it->second], it->second, p) && p.point >= 0)
      extra.push_back({v, p});
  }
  ws.extra_places = std::move(extra);
  // The band grows with the motion: a few rings per element size moved.
  const int rings = std::clamp(static_cast<int>(std::ceil(2.0 * max_move)) + 2, 2, 12);
  std::vector<int> depth;
  const std::vector<int> free_band = band(ws, moved, rings, depth);
  spread(ws, free_band, depth, disp, 2 * rings);
  for (int v : moved) activate_around(ws, v);
  for (int v : free_band) activate_around(ws, v);
  return static_cast<int>(moved.size() + free_band.size());
}

}  // namespace ralign
