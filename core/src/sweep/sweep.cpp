#include "sweep/sweep.hpp"

#include <algorithm>
#include <cmath>

#include "curves/curve_search.hpp"
#include "metric/local_optimizer.hpp"
#include "sweep/coverage.hpp"
#include "sweep/projection.hpp"

namespace ralign {
namespace {

struct Neighbours {
  int prev = -1, next = -1;
};

// Previous and next on-curve node of every on-curve node, in curve order.
std::vector<Neighbours> curve_neighbours(const Problem& p, const MeshState& s) {
  std::vector<Neighbours> nb(s.num_nodes());
  const auto orders = curve_orders(p, s);
  for (size_t c = 0; c < orders.size(); ++c) {
    const auto& e = orders[c];
    const int m = static_cast<int>(e.size());
    for (int i = 0; i < m; ++i) {
      if (s.place[e[i].node].curve != static_cast<int>(c)) continue;  // a shared pin
      Neighbours& n = nb[e[i].node];
      if (i > 0 || p.curves[c].closed) n.prev = e[(i - 1 + m) % m].node;
      if (i + 1 < m || p.curves[c].closed) n.next = e[(i + 1) % m].node;
      if (m == 1) n.prev = n.next = -1;
    }
  }
  return nb;
}

double key_of(const MeshState& s, int v, int c, double fallback) {
  if (v < 0) return fallback;
  const double k = curve_key_of(s, v, c);
  return std::isnan(k) ? fallback : k;
}

MoveSettings move_settings(const Problem& p) {
  MoveSettings m;
  m.n = p.options.n;
  m.max_iterations = p.tuning().move.iterations;
  m.step_tolerance = p.tuning().move.step_tolerance;
  m.untangle_delta = p.tuning().untangle_delta;
  return m;
}

class Sweeper {
 public:
  Sweeper(const Problem& p, MeshState& s, Schedule& sched)
      : p_(p), s_(s), sched_(sched), nb_(curve_neighbours(p, s)), settings_(move_settings(p)) {}

  void visit(int v) {
    ++stats_.visited;
    const Vec3 old = p_.geometry.position(s_, v);
    const Chart chart = p_.geometry.chart_of(s_, v);
    const Vec2 here = p_.geometry.local_mesh(s_, v, chart, local_);
    if (chart.curve_plane) {
      move(v);
    } else if (s_.role[v] == NodeRole::Free) {  // off the curves' plane: smoothing only
      p_.geometry.place(s_, v, chart, minimize_free(local_, here, settings_).x);
    }
    const double moved = (p_.geometry.position(s_, v) - old).norm();
    stats_.largest_move = std::max(stats_.largest_move, moved / p_.size(v));
    if (moved > p_.move_tolerance * p_.size(v)) {
      ++stats_.moved;
      sched_.activate_around(p_.topo(), v);
    }
  }

  SweepStats stats() const { return stats_; }

 private:
  void move(int v) {
    switch (s_.role[v]) {
      case NodeRole::OnCurve:
        move_along_curve(v);
        break;
      case NodeRole::Free:
        if (sched_.hold[v] > 0) {
          --sched_.hold[v];
          smooth(v);
        } else if (!project(v)) {
          smooth(v);
        }
        break;
      case NodeRole::OnBoundary:
        move_along_boundary(v);
        break;
      default:
        return;
    }
  }

  bool project(int v) {
    CurveCandidate best;
    if (!best_projection(p_, s_, sched_, v, local_, best, scratch_)) return false;
    if (!p_.geometry.place(s_, v, best.x)) return false;
    s_.role[v] = NodeRole::OnCurve;
    s_.place[v] = {best.curve, best.segment, best.t, -1};
    ++stats_.projected;
    return true;
  }

  // The search interval of an admissible on-curve node: half an element
  // either way of where it is, within its neighbours.
  std::pair<double, double> near_window(int v, int c, double lo, double hi) const {
    const Tuning::Search& t = p_.tuning().search;
    const Curve& curve = p_.curves[c];
    const double S = curve.num_segments();
    const double k = curve_key(s_.place[v]);
    const int sg = s_.place[v].segment;
    const double seg_len = std::max(curve.arc_start[sg + 1] - curve.arc_start[sg], 1e-300);
    const double w = std::clamp(t.slide_window * p_.size(v) / seg_len, t.min_window, 1.0);
    auto gap = [&](double from, double to) {
      return curve.closed ? std::fmod(to - from + 2 * S, S) : to - from;
    };
    const double below = nb_[v].prev < 0 ? w : std::min(w, gap(lo, k));
    const double above = nb_[v].next < 0 ? w : std::min(w, gap(k, hi));
    return {k - below, k + above};
  }

  void move_along_curve(int v) {
    const int c = s_.place[v].curve;
    const double S = p_.curves[c].num_segments();
    const double lo = key_of(s_, nb_[v].prev, c, -1.0);
    const double hi = key_of(s_, nb_[v].next, c, S + 1.0);
    CurveCandidate best;
    const bool valid = min_sigma(local_, s_.pos[v]) > 0.0;
    const double eps = admissible_epsilon(p_, s_, sched_, v, local_);
    const bool admissible_here = valid && admissible(local_, s_.pos[v], eps);
    bool found;
    if (admissible_here) {
      // A node already well placed searches near where it is; the whole
      // stretch between its neighbours only when its place is no longer
      // admissible.
      const auto [from, to] = near_window(v, c, lo, hi);
      found = best_in_interval(p_, s_, v, local_, c, from, to, eps, best);
    } else {
      found = best_on_own_curve(p_, s_, sched_, v, local_, lo, hi, best, scratch_);
    }
    if (found) {
      const double delta = p_.tuning().search.delta * sigma_scale(local_, s_.pos[v]);
      const double value_here = objective_value(local_, s_.pos[v], p_.options.n, delta);
      if ((best.value < value_here || !valid) && p_.geometry.place(s_, v, best.x))
        s_.place[v] = {c, best.segment, best.t, -1};
      return;
    }
    // Section 4.3: extract nodes whose position is no longer admissible.
    if (!admissible_here) {
      s_.role[v] = rest_role(p_.ref, p_.options, v);
      s_.place[v] = {};
      sched_.hold[v] = p_.tuning().extract_hold;
      ++stats_.extracted;
      if (s_.role[v] == NodeRole::Free) smooth(v);
    }
  }

  void smooth(int v) { p_.geometry.place(s_, v, minimize_free(local_, s_.pos[v], settings_).x); }

  // Along the node's boundary loop, between its loop neighbours (never
  // onto them), piece by straight piece: it stays on the reference
  // boundary, and corners (which never move) bound its way.
  void move_along_boundary(int v) {
    const Boundary& bd = p_.ref.boundary;
    const int loop = bd.loop_of(v);
    const double len = bd.length(loop);
    const double s0 = bd.locate(v, s_.pos[v]);
    auto unwrapped = [&](int w, double sign) {  // w's arc, on v's side of the loop
      double s = bd.locate(w, s_.pos[w]);
      while (sign * (s - s0) <= 0) s += sign * len;
      return s;
    };
    const double reach = p_.tuning().boundary_reach;
    const double lo = s0 + reach * (unwrapped(bd.prev(v), -1) - s0);
    const double hi = s0 + reach * (unwrapped(bd.next(v), 1) - s0);
    const double delta = choose_delta(min_sigma(local_, s_.pos[v]), sigma_scale(local_, s_.pos[v]),
                                      settings_.untangle_delta);
    Vec2 best = s_.pos[v];
    double best_value = objective_value(local_, best, p_.options.n, delta);
    for (const BoundaryPiece& piece : bd.pieces(loop, lo, hi)) {
      const double from = std::clamp(s0, piece.s0, piece.s1);
      const Vec2 x0 = piece.x0 + (from - piece.s0) * piece.direction;
      const MoveResult m = minimize_on_line(local_, x0, piece.direction, piece.s0 - from,
                                            piece.s1 - from, settings_);
      const double value = objective_value(local_, m.x, p_.options.n, delta);
      if (value < best_value) {
        best = m.x;
        best_value = value;
      }
    }
    if (best != s_.pos[v]) p_.geometry.place(s_, v, best);
  }

  const Problem& p_;
  MeshState& s_;
  Schedule& sched_;
  std::vector<Neighbours> nb_;
  LocalMesh local_;
  std::vector<SegmentRef> scratch_;
  MoveSettings settings_;
  SweepStats stats_;
};

double distance_to_curves(const Problem& p, const MeshState& s, int v,
                          std::vector<SegmentRef>& scratch) {
  p.index.query(local_box(p, s, v), scratch);
  double d = std::numeric_limits<double>::infinity();
  for (const SegmentRef& r : scratch) {
    const CubicSegment& seg = p.curves[r.curve].segments[r.segment];
    d = std::min(d, (seg.eval(seg.closest_t(s.pos[v])) - s.pos[v]).norm());
  }
  return d;
}

// Visiting order: on-curve nodes first, then free nodes near a curve from
// the closest outwards (the nearest node gets the curve, its neighbours then
// find their place relative to it), then everything else.
std::vector<int> visit_order(const Problem& p, const MeshState& s, const Schedule& sched,
                             const std::vector<int>& active) {
  std::vector<int> on, rest;
  std::vector<std::pair<double, int>> near;
  std::vector<SegmentRef> scratch;
  for (int v : active) {
    if (!s.movable(v)) continue;
    if (s.role[v] == NodeRole::OnCurve) {
      on.push_back(v);
    } else if (s.role[v] == NodeRole::Free && sched.hold[v] == 0 &&
               p.geometry.faces_curve_plane(s, v)) {
      const double d = distance_to_curves(p, s, v, scratch);
      if (std::isfinite(d))
        near.push_back({d / p.size(v), v});
      else
        rest.push_back(v);
    } else {
      rest.push_back(v);
    }
  }
  std::sort(near.begin(), near.end());
  for (const auto& [d, v] : near) on.push_back(v);
  on.insert(on.end(), rest.begin(), rest.end());
  return on;
}

}  // namespace

SweepStats sweep(const Problem& p, MeshState& s, Schedule& sched) {
  const std::vector<int> order = visit_order(p, s, sched, sched.take_active());
  Sweeper sweeper(p, s, sched);
  for (int v : order) sweeper.visit(v);
  return sweeper.stats();
}

int release_forced(const Problem& p, MeshState& s, Schedule& sched) {
  int released = 0;
  LocalMesh local;
  for (int v : s.touched_nodes) {  // a forced node has been moved
    if (s.role[v] != NodeRole::Forced) continue;
    p.geometry.local_mesh(s, v, local);
    if (min_sigma(local, s.pos[v]) > 0.0) {
      s.role[v] = NodeRole::OnCurve;
      sched.activate_around(p.topo(), v);
      ++released;
    }
  }
  return released;
}

std::vector<int> touched_triangles(const Problem& p, const MeshState& s) {
  std::vector<int> faces;
  for (int v : s.touched_nodes)
    for (const int* f = p.topo().triangles_begin(v); f != p.topo().triangles_end(v); ++f) {
      // Each triangle once: from its lowest touched node.
      const Triangle& t = p.ref.mesh.triangles[*f];
      bool lowest = true;
      for (int w : t) lowest = lowest && (w >= v || !s.touched[w]);
      if (lowest) faces.push_back(*f);
    }
  return faces;
}

int count_inverted(const Problem& p, const MeshState& s) {
  int n = 0;
  if (p.start.has_quality && p.start.quality.inverted == 0 && s.few_touched()) {
    // Only triangles at moved nodes can have turned over.
    for (int f : touched_triangles(p, s)) n += p.geometry.inverted(s, f);
    return n;
  }
  for (int f = 0; f < p.ref.mesh.num_triangles(); ++f) n += p.geometry.inverted(s, f);
  return n;
}

}  // namespace ralign
