#include "sweep/prescribed_points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ralign {

CurvePlace pin_place(const Curve& curve, int c, int q) {
  const CurvePin& pin = curve.pins[q];
  return {c, pin.segment, pin.t, q};
}

namespace {

// Pinned nodes are curve nodes: among the candidates, not the whole mesh.
bool is_met(const MeshState& s, const std::vector<int>& pinned, int c, int q) {
  for (int v : pinned)
    if (s.role[v] == NodeRole::Pinned && s.place[v].curve == c && s.place[v].pin == q) return true;
  for (const auto& [v, place] : s.extra_places)
    if (place.curve == c && place.pin == q) return true;
  return false;
}

// A node already pinned at this very position (curves that meet there).
int pinned_at(const Problem& p, const MeshState& s, const std::vector<int>& pinned, const Vec2& x) {
  for (int v : pinned)
    if (s.role[v] == NodeRole::Pinned && (s.pos[v] - x).norm() <= 1e-9 * p.size(v)) return v;
  return -1;
}

// The candidates of a pin: an interior node, free or on the same curve,
// for a place inside; for a place on the boundary, a boundary node of that
// loop that is not a corner (or is the corner there).
bool may_pin(const Problem& p, const MeshState& s, int v, int c, const CurvePin& pin) {
  const bool same_curve = s.place[v].curve == c;
  if (pin.boundary_loop < 0)
    return (s.role[v] == NodeRole::Free || (s.role[v] == NodeRole::OnCurve && same_curve)) &&
           p.geometry.faces_curve_plane(s, v);
  const Boundary& b = p.ref.boundary;
  if (b.loop_of(v) != pin.boundary_loop) return false;
  if (b.is_corner(v)) return (s.pos[v] - pin.x).norm() <= 1e-9 * p.size(v);
  const bool on_this_curve =
      (s.role[v] == NodeRole::OnCurve || s.role[v] == NodeRole::OnWall) && same_curve;
  return s.role[v] == NodeRole::Fixed || s.role[v] == NodeRole::OnBoundary || on_this_curve;
}

// A boundary node reaches the pin only between its loop neighbours.
bool reaches(const Problem& p, const MeshState& s, int v, const CurvePin& pin) {
  if (pin.boundary_loop < 0) return true;
  const Boundary& b = p.ref.boundary;
  const double len = b.length(pin.boundary_loop);
  auto offset = [&](int w) {  // w's arc minus the pin's, in (-len/2, len/2]
    double d = std::fmod(b.locate(w, s.pos[w]) - pin.boundary_s, len);
    if (d > len / 2) d -= len;
    if (d <= -len / 2) d += len;
    return d;
  };
  const double here = offset(v);
  if (here == 0) return true;
  // The pin must lie between v and the neighbour on its side.
  const double other = here > 0 ? offset(b.prev(v)) : offset(b.next(v));
  return here > 0 ? other < 0 : other > 0;
}

// Best candidate by local quality at x; -1 when none stays valid.
int best_candidate(const Problem& p, const MeshState& s, int c, const CurvePin& pin, int& nearest) {
  LocalMesh local;
  int best = -1;
  double best_q = 0, nearest_d = std::numeric_limits<double>::infinity();
  for (int v = 0; v < s.num_nodes(); ++v) {
    if (!may_pin(p, s, v, c, pin) || !reaches(p, s, v, pin)) continue;
    const double d = (s.pos[v] - pin.x).norm();
    if (d < nearest_d) {
      nearest_d = d;
      nearest = v;
    }
    if (d > p.tuning().pin_radius * p.size(v)) continue;
    p.geometry.local_mesh(s, v, local);
    const double q = min_quality(local, pin.x);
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
  std::vector<int> pinned;  // the pinned nodes, kept up to date below
  for (int v : curve_node_candidates(p, s))
    if (s.role[v] == NodeRole::Pinned) pinned.push_back(v);
  for (int c = 0; c < static_cast<int>(p.curves.size()); ++c) {
    const Curve& curve = p.curves[c];
    for (int q = 0; q < static_cast<int>(curve.pins.size()); ++q) {
      if (is_met(s, pinned, c, q)) continue;
      const CurvePin& pin = curve.pins[q];
      const CurvePlace place = pin_place(curve, c, q);
      if (const int v = pinned_at(p, s, pinned, pin.x); v >= 0) {
        s.extra_places.push_back({v, place});
        continue;
      }
      int nearest = -1;
      int v = best_candidate(p, s, c, pin, nearest);
      if (v < 0) v = nearest;
      if (v < 0 || !p.geometry.place(s, v, pin.x)) continue;
      s.role[v] = NodeRole::Pinned;
      s.place[v] = place;
      pinned.push_back(v);
      sched.activate_around(p.topo(), v);
      ++placed;
    }
  }
  return placed;
}

}  // namespace ralign
