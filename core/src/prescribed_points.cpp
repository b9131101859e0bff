#include "ralign/prescribed_points.hpp"

#include <algorithm>
#include <cmath>

#include "ralign/coverage.hpp"

namespace ralign {

CurvePlace point_place(const Curve& curve, int c, int p) {
  const int S = curve.num_segments();
  if (!curve.closed && p == S) return {c, S - 1, 1.0, p};
  return {c, p, 0.0, p};
}

namespace {

bool is_met(const Workspace& ws, int c, int p) {
  for (int v = 0; v < ws.num_nodes(); ++v)
    if (ws.role[v] == NodeRole::Pinned && ws.place[v].curve == c && ws.place[v].point == p)
      return true;
  for (const auto& [v, place] : ws.extra_places)
    if (place.curve == c && place.point == p) return true;
  return false;
}

// A node already pinned at this very position (curves that meet there).
int pinned_at(const Workspace& ws, const Vec2& x) {
  for (int v = 0; v < ws.num_nodes(); ++v)
    if (ws.role[v] == NodeRole::Pinned && (ws.pos[v] - x).norm() <= 1e-9 * ws.size[v]) return v;
  return -1;
}

bool may_pin(const Workspace& ws, int v, int c) {
  const bool role_ok =
      ws.role[v] == NodeRole::Free || (ws.role[v] == NodeRole::OnCurve && ws.place[v].curve == c);
  return role_ok && over_plane(ws, v);
}

// Best candidate by local quality at x; -1 when no candidate stays valid.
int best_candidate(const Workspace& ws, const Vec2& x, int c, int& nearest) {
  LocalMesh local;
  int best = -1;
  double best_q = 0, nearest_d = std::numeric_limits<double>::infinity();
  for (int v = 0; v < ws.num_nodes(); ++v) {
    if (!may_pin(ws, v, c)) continue;
    const double d = (ws.pos[v] - x).norm();
    if (d < nearest_d) {
      nearest_d = d;
      nearest = v;
    }
    if (d > 1.5 * ws.size[v]) continue;
    gather_local(ws, v, local);
    const double q = min_quality(local, x);
    if (q > best_q) {
      best_q = q;
      best = v;
    }
  }
  return best;
}

}  // namespace

int pin_points(Workspace& ws) {
  int placed = 0;
  for (int c = 0; c < static_cast<int>(ws.curves.size()); ++c) {
    const Curve& curve = ws.curves[c];
    for (int p : curve.pinned) {
      if (is_met(ws, c, p)) continue;
      const Vec2 x = curve.points[p];
      const CurvePlace place = point_place(curve, c, p);
      if (const int v = pinned_at(ws, x); v >= 0) {
        ws.extra_places.push_back({v, place});
        continue;
      }
      int nearest = -1;
      int v = best_candidate(ws, x, c, nearest);
      if (v < 0) v = nearest;
      if (v < 0 || !move_node(ws, v, x)) continue;
      ws.role[v] = NodeRole::Pinned;
      ws.place[v] = place;
      activate_around(ws, v);
      ++placed;
    }
  }
  return placed;
}

}  // namespace ralign
