#include "ralign/prescribed_points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ralign {

CurvePlace point_place(const Curve& curve, int c, int p) {
  const int S = curve.num_segments();
  if (!curve.closed && p == S) return {c, S - 1, 1.0, p};
  return {c, p, 0.0, p};
}

namespace {

bool is_met(const MeshState& s, int c, int p) {
  for (int v = 0; v < s.num_nodes(); ++v)
    if (s.role[v] == NodeRole::Pinned && s.place[v].curve == c && s.place[v].point == p)
      return true;
  for (const auto& [v, place] : s.extra_places)
    if (place.curve == c && place.point == p) return true;
  return false;
}

// A node already pinned at this very position (curves that meet there).
int pinned_at(const Problem& p, const MeshState& s, const Vec2& x) {
  for (int v = 0; v < s.num_nodes(); ++v)
    if (s.role[v] == NodeRole::Pinned && (s.pos[v] - x).norm() <= 1e-9 * p.size(v)) return v;
  return -1;
}

bool may_pin(const Problem& p, const MeshState& s, int v, int c) {
  const bool role_ok =
      s.role[v] == NodeRole::Free || (s.role[v] == NodeRole::OnCurve && s.place[v].curve == c);
  return role_ok && p.geometry.faces_curve_plane(s, v);
}

// Best candidate by local quality at x; -1 when no candidate stays valid.
int best_candidate(const Problem& p, const MeshState& s, const Vec2& x, int c, int& nearest) {
  LocalMesh local;
  int best = -1;
  double best_q = 0, nearest_d = std::numeric_limits<double>::infinity();
  for (int v = 0; v < s.num_nodes(); ++v) {
    if (!may_pin(p, s, v, c)) continue;
    const double d = (s.pos[v] - x).norm();
    if (d < nearest_d) {
      nearest_d = d;
      nearest = v;
    }
    if (d > p.tuning().pin_radius * p.size(v)) continue;
    p.geometry.local_mesh(s, v, local);
    const double q = min_quality(local, x);
    if (q > best_q) {
      best_q = q;
      best = v;
    }
  }
  return best;
}

}  // namespace

int pin_points(const Problem& p, MeshState& s, Schedule& sched) {
  int placed = 0;
  for (int c = 0; c < static_cast<int>(p.curves.size()); ++c) {
    const Curve& curve = p.curves[c];
    for (int q : curve.pinned) {
      if (is_met(s, c, q)) continue;
      const Vec2 x = curve.points[q];
      const CurvePlace place = point_place(curve, c, q);
      if (const int v = pinned_at(p, s, x); v >= 0) {
        s.extra_places.push_back({v, place});
        continue;
      }
      int nearest = -1;
      int v = best_candidate(p, s, x, c, nearest);
      if (v < 0) v = nearest;
      if (v < 0 || !p.geometry.place(s, v, x)) continue;
      s.role[v] = NodeRole::Pinned;
      s.place[v] = place;
      sched.activate_around(p.topo(), v);
      ++placed;
    }
  }
  return placed;
}

}  // namespace ralign
