#include "sweep/warm_start.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>

#include "support/clamped_int.hpp"
#include "sweep/prescribed_points.hpp"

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

// The pin of the moved curve that is old pin q: the same point, or for a
// meeting of curves the nearest meeting. -1 when there is none.
int matching_pin(const Curve& old_c, const Curve& new_c, int q) {
  const CurvePin& o = old_c.pins[q];
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (int j = 0; j < static_cast<int>(new_c.pins.size()); ++j) {
    const CurvePin& n = new_c.pins[j];
    if (o.point >= 0) {
      if (n.point == o.point) return j;
    } else if (n.point < 0 && (n.x - o.x).norm() < best_d) {
      best_d = (n.x - o.x).norm();
      best = j;
    }
  }
  return best;
}

// The new place of an on-curve node whose curve moved.
bool carry_place(const Curve& old_c, const Curve& new_c, int ci, CurvePlace& p) {
  if (p.pin >= 0) {
    if (const int j = matching_pin(old_c, new_c, p.pin); j >= 0) {
      p = pin_place(new_c, ci, j);
      return true;
    }
    p.pin = -1;  // no longer pinned: slide on
  }
  if (old_c.num_segments() == new_c.num_segments() && old_c.closed == new_c.closed) {
    p.curve = ci;
    return true;
  }
  p = at_fraction(new_c, ci, old_c.arc(p.segment, p.t) / old_c.length());
  return true;
}

Vec2 place_point(const Curve& c, const CurvePlace& p) {
  return p.pin >= 0 ? c.pins[p.pin].x : c.segments[p.segment].eval(p.t);
}

// Free nodes within `rings` of the seeds, with their ring number in depth
// (0 for the seeds, -1 outside).
std::vector<int> free_rings(const Problem& p, const MeshState& s, const std::vector<int>& seeds,
                            int rings, std::vector<int>& depth) {
  depth.assign(s.num_nodes(), -1);
  std::vector<int> frontier = seeds, all;
  for (int v : seeds) depth[v] = 0;
  for (int r = 1; r <= rings; ++r) {
    std::vector<int> next;
    for (int v : frontier)
      for (const int* w = p.topo().neighbours_begin(v); w != p.topo().neighbours_end(v); ++w)
        if (depth[*w] < 0 && s.movable(*w) && !s.on_curve(*w)) {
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
void spread(const Problem& p, MeshState& s, const std::vector<int>& free_band,
            const std::vector<int>& depth, Vec2* disp, int iterations) {
  std::vector<Vec2> next(free_band.size());  // the band's alone: the mesh may be large
  for (int it = 0; it < iterations; ++it) {
    for (size_t i = 0; i < free_band.size(); ++i) {
      const int v = free_band[i];
      Vec2 sum = Vec2::Zero();
      int n = 0;
      for (const int* w = p.topo().neighbours_begin(v); w != p.topo().neighbours_end(v); ++w) {
        sum += depth[*w] >= 0 ? disp[*w] : Vec2::Zero();
        ++n;
      }
      next[i] = n ? Vec2(sum / n) : Vec2::Zero();
    }
    for (size_t i = 0; i < free_band.size(); ++i) disp[free_band[i]] = next[i];
  }
  for (int v : free_band) p.geometry.place(s, v, s.pos[v] + disp[v]);
}

// "Where that stays admissible": a carried node whose local mesh is not
// valid at its new place goes back to its reference position, free; a
// pinned one is pinned again from scratch by pin_points.
void drop_inadmissible(const Problem& p, MeshState& s, const std::vector<int>& carried) {
  LocalMesh local;
  const double keep = p.tuning().warm.keep_fraction * p.options.epsilon;
  for (int pass = 0; pass < 3; ++pass) {  // a reset can spoil a neighbour's place
    bool changed = false;
    for (int v : carried) {
      if (!s.on_curve(v)) continue;
      p.geometry.local_mesh(s, v, local);
      if (min_sigma(local, s.pos[v]) > keep * sigma_scale(local, s.pos[v])) continue;
      p.geometry.put(s, v, p.ref.position(v));
      s.role[v] = rest_role(p.ref, p.options, v);
      s.place[v] = {};
      changed = true;
    }
    if (!changed) break;
  }
  std::vector<std::pair<int, CurvePlace>> extra;
  for (const auto& e : s.extra_places)
    if (s.role[e.first] == NodeRole::Pinned) extra.push_back(e);
  s.extra_places = std::move(extra);
}

}  // namespace

int carry_to_moved_curves(const Problem& p, MeshState& s, Schedule& sched) {
  const Tuning::Warm& t = p.tuning().warm;
  const std::vector<Curve>& old_curves = p.start.curves;
  std::map<std::string, int> by_id;
  for (int c = 0; c < static_cast<int>(p.curves.size()); ++c) by_id[p.curves[c].id] = c;
  // Read only at the carried nodes and the band, and set there first: not
  // cleared for the whole mesh, which a large mesh would pay every step.
  const std::unique_ptr<Vec2[]> disp(new Vec2[s.num_nodes()]);
  std::vector<int> carried, released;
  double max_move = 0;
  for (int v : p.start_curve_nodes) {
    if (s.role[v] == NodeRole::OnWall) continue;  // assigned afresh (wall_nodes.hpp)
    const auto it = by_id.find(old_curves[s.place[v].curve].id);
    if (it != by_id.end()) {
      const Curve& nc = p.curves[it->second];
      carry_place(old_curves[s.place[v].curve], nc, it->second, s.place[v]);
      s.role[v] = s.place[v].pin >= 0 ? NodeRole::Pinned : NodeRole::OnCurve;
      const Vec2 to = place_point(nc, s.place[v]);
      const Vec2 ref = p.geometry.to_curve_plane(p.ref.position(v));
      // A node drifted too far from its reference position lets go (Tuning::Warm::slip).
      if ((to - ref).norm() <= t.slip * p.size(v)) {
        const Vec2 from = s.pos[v];
        if (p.geometry.place(s, v, to)) {
          disp[v] = to - from;
          max_move = std::max(max_move, disp[v].norm() / p.size(v));
          carried.push_back(v);
          continue;
        }
      }
    }
    s.role[v] = rest_role(p.ref, p.options, v);  // removed curve, or slipped
    s.place[v] = {};
    released.push_back(v);
  }
  std::vector<std::pair<int, CurvePlace>> extra;
  for (auto [v, pl] : s.extra_places) {
    const auto it = by_id.find(old_curves[pl.curve].id);
    if (it == by_id.end() || pl.pin < 0 || s.role[v] != NodeRole::Pinned) continue;
    if (carry_place(old_curves[pl.curve], p.curves[it->second], it->second, pl) && pl.pin >= 0)
      extra.push_back({v, pl});
  }
  s.extra_places = std::move(extra);
  // Around released nodes the mesh goes back to the reference.
  std::vector<int> depth;
  std::vector<int> reset = free_rings(p, s, released, t.reset_rings, depth);
  reset.insert(reset.end(), released.begin(), released.end());
  for (int v : reset) p.geometry.put(s, v, p.ref.position(v));
  drop_inadmissible(p, s, carried);
  // The carried nodes' motion is spread over a band that grows with it.
  const int rings =
      clamped_int(std::ceil(t.band_per_move * max_move) + t.min_band, t.min_band, t.max_band);
  const std::vector<int> band = free_rings(p, s, carried, rings, depth);
  for (int v : band) disp[v] = Vec2::Zero();  // the seeds (carried) are never in the band
  spread(p, s, band, depth, disp.get(), 2 * rings);
  const double tol = p.move_tolerance;
  for (int v : carried)
    if (disp[v].norm() > tol * p.size(v)) sched.activate_around(p.topo(), v);
  for (int v : reset) sched.activate_around(p.topo(), v);
  for (int v : band)
    if (disp[v].norm() > tol * p.size(v)) sched.activate_around(p.topo(), v);
  return static_cast<int>(carried.size() + reset.size() + band.size());
}

}  // namespace ralign
