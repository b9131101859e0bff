#include "ralign/sweep.hpp"

#include <algorithm>
#include <cmath>

#include "ralign/coverage.hpp"
#include "ralign/curve_search.hpp"
#include "ralign/local_optimizer.hpp"
#include "ralign/projection.hpp"

namespace ralign {
namespace {

struct Neighbours {
  int prev = -1, next = -1;
};

// Previous and next on-curve node of every on-curve node, in curve order.
std::vector<Neighbours> curve_neighbours(const Workspace& ws) {
  std::vector<Neighbours> nb(ws.num_nodes());
  const auto orders = curve_orders(ws);
  for (size_t c = 0; c < orders.size(); ++c) {
    const auto& e = orders[c];
    const int m = static_cast<int>(e.size());
    for (int i = 0; i < m; ++i) {
      if (ws.place[e[i].node].curve != static_cast<int>(c)) continue;  // a shared pin
      Neighbours& n = nb[e[i].node];
      if (i > 0 || ws.curves[c].closed) n.prev = e[(i - 1 + m) % m].node;
      if (i + 1 < m || ws.curves[c].closed) n.next = e[(i + 1) % m].node;
      if (m == 1) n.prev = n.next = -1;
    }
  }
  return nb;
}

double key_of(const Workspace& ws, int v, int c, double fallback) {
  if (v < 0) return fallback;
  const double k = curve_key_of(ws, v, c);
  return std::isnan(k) ? fallback : k;
}

class Sweeper {
 public:
  explicit Sweeper(Workspace& ws) : ws_(ws), nb_(curve_neighbours(ws)) {
    settings_.n = ws.options.n;
  }

  void visit(int v) {
    ++stats_.visited;
    const Vec2 old = ws_.pos[v];
    const Vec3 old3 = ws_.surface ? ws_.pos3[v] : Vec3::Zero();
    if (ws_.surface && !over_plane(ws_, v)) {
      smooth_on_local_plane(v);  // away from the plane of the curves (ref. [1])
    } else {
      gather_local(ws_, v, local_);
      move(v);
    }
    const double moved = ws_.surface ? (ws_.pos3[v] - old3).norm() : (ws_.pos[v] - old).norm();
    if (moved > ws_.options.tolerance * ws_.size[v]) {
      ++stats_.moved;
      activate_around(ws_, v);
    }
  }

  SweepStats stats() const { return stats_; }

 private:
  void move(int v) {
    switch (ws_.role[v]) {
      case NodeRole::OnCurve:
        slide(v);
        break;
      case NodeRole::Free:
        if (ws_.hold[v] > 0) {
          --ws_.hold[v];
          smooth(v);
        } else if (!project(v)) {
          smooth(v);
        }
        break;
      case NodeRole::Sliding:
        slide_boundary(v);
        break;
      default:
        return;
    }
  }

  bool project(int v) {
    CurveCandidate best;
    if (!best_projection(ws_, v, local_, best, scratch_)) return false;
    if (!move_node(ws_, v, best.x)) return false;
    ws_.role[v] = NodeRole::OnCurve;
    ws_.place[v] = {best.curve, best.segment, best.t, -1};
    ++stats_.projected;
    return true;
  }

  void slide(int v) {
    const int c = ws_.place[v].curve;
    const double S = ws_.curves[c].num_segments();
    const double lo = key_of(ws_, nb_[v].prev, c, -1.0);
    const double hi = key_of(ws_, nb_[v].next, c, S + 1.0);
    CurveCandidate best;
    const bool valid = min_sigma(local_, ws_.pos[v]) > 0.0;
    const double eps = admissible_epsilon(ws_, v, local_);
    const bool settled = valid && admissible(local_, ws_.pos[v], eps);
    bool found;
    if (settled) {
      // A node already well placed searches near where it is, half an
      // element either way; the whole stretch between its neighbours is
      // searched only when its place is no longer admissible.
      const Curve& curve = ws_.curves[c];
      const double k = curve_key(ws_.place[v]);
      const int sg = ws_.place[v].segment;
      const double w = std::clamp(
          0.5 * ws_.size[v] / std::max(curve.arc_start[sg + 1] - curve.arc_start[sg], 1e-300), 0.02,
          1.0);
      auto gap = [&](double from, double to) {
        return curve.closed ? std::fmod(to - from + 2 * S, S) : to - from;
      };
      const double below = nb_[v].prev < 0 ? w : std::min(w, gap(lo, k));
      const double above = nb_[v].next < 0 ? w : std::min(w, gap(k, hi));
      found = best_in_interval(ws_, v, local_, c, k - below, k + above, eps, best);
    } else {
      found = best_slide(ws_, v, local_, lo, hi, best, scratch_);
    }
    if (found) {
      const double delta = 1e-2 * sigma_scale(local_, ws_.pos[v]);
      const double here = objective_value(local_, ws_.pos[v], ws_.options.n, delta);
      if ((best.value < here || !valid) && move_node(ws_, v, best.x))
        ws_.place[v] = {c, best.segment, best.t, -1};
      return;
    }
    // Section 4.3: extract nodes whose position is no longer admissible.
    if (!settled) {
      ws_.role[v] = NodeRole::Free;
      ws_.place[v] = {};
      ws_.hold[v] = 2;
      ++stats_.extracted;
      smooth(v);
    }
  }

  void smooth(int v) { move_node(ws_, v, minimize_free(local_, ws_.pos[v], settings_).x); }

  // Surface smoothing on the node's own plane, mapped back onto the
  // reference surface by closest point.
  void smooth_on_local_plane(int v) {
    if (ws_.role[v] != NodeRole::Free) return;
    const PlaneFrame frame = PlaneFrame::at(ws_.pos3[v], star_normal(ws_, v));
    gather_local_in(ws_, v, frame, local_);
    const Vec2 q = minimize_free(local_, Vec2::Zero(), settings_).x;
    const SurfacePoint p = ws_.ref_surface->closest(frame.to_space(q), ws_.face[v]);
    mark_touched(ws_, v);
    ws_.pos3[v] = p.x;
    ws_.face[v] = p.face;
    ws_.pos[v] = ws_.ref_surface->plane().to_plane(p.x);
  }

  void slide_boundary(int v) {
    const Vec2 d = ws_.slide_dir[v];
    double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
    for (const int* w = ws_.topo->neighbours_begin(v); w != ws_.topo->neighbours_end(v); ++w) {
      if (!ws_.topo->is_boundary_node[*w]) continue;
      const double s = (ws_.pos[*w] - ws_.pos[v]).dot(d);
      if (s > 0) hi = std::min(hi, 0.9 * s);
      if (s < 0) lo = std::max(lo, 0.9 * s);
    }
    if (!std::isfinite(lo) || !std::isfinite(hi)) return;
    move_node(ws_, v, minimize_on_line(local_, ws_.pos[v], d, lo, hi, settings_).x);
  }

  Workspace& ws_;
  std::vector<Neighbours> nb_;
  LocalMesh local_;
  std::vector<SegmentRef> scratch_;
  MoveSettings settings_;
  SweepStats stats_;
};

double distance_to_curves(const Workspace& ws, int v, std::vector<SegmentRef>& scratch) {
  ws.index.query(local_box(ws, v), scratch);
  double d = std::numeric_limits<double>::infinity();
  for (const SegmentRef& r : scratch) {
    const CubicSegment& s = ws.curves[r.curve].segments[r.segment];
    d = std::min(d, (s.eval(s.closest_t(ws.pos[v])) - ws.pos[v]).norm());
  }
  return d;
}

// Visiting order: on-curve nodes first, then free nodes near a curve from
// the closest outwards (the nearest node gets the curve, its neighbours then
// find their place relative to it), then everything else.
std::vector<int> visit_order(const Workspace& ws, const std::vector<int>& active) {
  std::vector<int> on, rest;
  std::vector<std::pair<double, int>> near;
  std::vector<SegmentRef> scratch;
  for (int v : active) {
    if (!ws.movable(v)) continue;
    if (ws.role[v] == NodeRole::OnCurve) {
      on.push_back(v);
    } else if (ws.role[v] == NodeRole::Free && ws.hold[v] == 0 && over_plane(ws, v)) {
      const double d = distance_to_curves(ws, v, scratch);
      if (std::isfinite(d))
        near.push_back({d / ws.size[v], v});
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

SweepStats sweep(Workspace& ws) {
  std::vector<int> active = std::move(ws.active_nodes);
  ws.active_nodes.clear();
  for (int v : active) ws.active[v] = 0;
  std::sort(active.begin(), active.end());  // node order, as a scan of the mesh gives
  const std::vector<int> order = visit_order(ws, active);
  Sweeper s(ws);
  for (int v : order) s.visit(v);
  return s.stats();
}

int release_forced(Workspace& ws) {
  int released = 0;
  LocalMesh local;
  for (int v : ws.touched_nodes) {  // a forced node has been moved
    if (ws.role[v] != NodeRole::Forced) continue;
    gather_local(ws, v, local);
    if (min_sigma(local, ws.pos[v]) > 0.0) {
      ws.role[v] = NodeRole::OnCurve;
      activate_around(ws, v);
      ++released;
    }
  }
  return released;
}

namespace {

bool inverted(const Workspace& ws, int f) {
  const Triangle& t = ws.mesh->triangles[f];
  if (ws.surface) {  // judged against the reference normals
    const Vec3 c = (ws.pos3[t[1]] - ws.pos3[t[0]]).cross(ws.pos3[t[2]] - ws.pos3[t[0]]);
    return c.dot(ws.ref_surface->normal(f)) <= 0.0;
  }
  const Vec2 e1 = ws.pos[t[1]] - ws.pos[t[0]], e2 = ws.pos[t[2]] - ws.pos[t[0]];
  return e1.x() * e2.y() - e1.y() * e2.x() <= 0.0;
}

}  // namespace

std::vector<int> touched_triangles(const Workspace& ws) {
  std::vector<int> faces;
  for (int v : ws.touched_nodes)
    for (const int* f = ws.topo->triangles_begin(v); f != ws.topo->triangles_end(v); ++f) {
      // Each triangle once: from its lowest touched node.
      const Triangle& t = ws.mesh->triangles[*f];
      bool lowest = true;
      for (int w : t) lowest = lowest && (w >= v || !ws.touched[w]);
      if (lowest) faces.push_back(*f);
    }
  return faces;
}

int count_inverted(const Workspace& ws) {
  int n = 0;
  const AlignmentState& s = *ws.start;
  if (s.has_quality && s.quality.inverted == 0 && few_touched(ws)) {
    // Only triangles at moved nodes can have turned over.
    for (int f : touched_triangles(ws)) n += inverted(ws, f);
    return n;
  }
  for (int f = 0; f < ws.mesh->num_triangles(); ++f) n += inverted(ws, f);
  return n;
}

}  // namespace ralign
