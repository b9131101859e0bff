#include "geometry/curve_network.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <tuple>

#include "support/clamped_int.hpp"

namespace ralign {
namespace {

// A pinned point of a curve: curve index, point index.
struct PointRef {
  int curve, point;
};

// The closest point of a curve to x among the segments whose box is within
// reach of it.
struct Closest {
  int segment = -1;
  double t = 0;
  Vec2 x = Vec2::Zero();
  double distance = std::numeric_limits<double>::infinity();
};

Closest closest_on(const Curve& c, const Vec2& x, double reach) {
  Closest best;
  for (int s = 0; s < c.num_segments(); ++s) {
    Box2 box = c.segments[s].bbox();
    box.lo -= Vec2(reach, reach);
    box.hi += Vec2(reach, reach);
    if (!box.contains(x)) continue;
    const double t = c.segments[s].closest_t(x);
    const Vec2 y = c.segments[s].eval(t);
    if ((y - x).norm() < best.distance) best = {s, t, y, (y - x).norm()};
  }
  return best;
}

// (segment, t) with t in [0, 1), except at the end of an open curve.
CurvePin meeting_pin(const Curve& c, int segment, double t, const Vec2& x) {
  if (t >= 1.0 && (c.closed || segment + 1 < c.num_segments())) {
    segment = (segment + 1) % c.num_segments();
    t = 0.0;
  }
  CurvePin pin;
  pin.segment = segment;
  pin.t = t;
  pin.x = x;
  return pin;
}

bool near_a_pin(const Curve& c, const Vec2& x, double tol) {
  return std::any_of(c.pins.begin(), c.pins.end(),
                     [&](const CurvePin& p) { return (p.x - x).norm() <= tol; });
}

void rebuild(std::vector<Curve>& curves, const std::vector<CurveSpec>& specs, int i) {
  std::vector<CurvePin> meetings;
  for (const CurvePin& p : curves[i].pins)
    if (p.point < 0) meetings.push_back(p);
  curves[i] = build_curve(specs[i]);
  curves[i].pins.insert(curves[i].pins.end(), meetings.begin(), meetings.end());
}

// Crossings of two segments: where their sampled polylines cross, refined
// by Newton on A(t) - B(u) = 0.
void crossings(const CubicSegment& a, const CubicSegment& b, std::vector<Vec2>& at,
               std::vector<std::pair<double, double>>& params) {
  const int k = 16;
  for (int i = 0; i < k; ++i) {
    const Vec2 p0 = a.eval(double(i) / k), p1 = a.eval(double(i + 1) / k);
    for (int j = 0; j < k; ++j) {
      const Vec2 q0 = b.eval(double(j) / k), q1 = b.eval(double(j + 1) / k);
      const Vec2 r = p1 - p0, s = q1 - q0;
      const double den = r.x() * s.y() - r.y() * s.x();
      if (den == 0) continue;
      const Vec2 d = q0 - p0;
      const double f = (d.x() * s.y() - d.y() * s.x()) / den;
      const double g = (d.x() * r.y() - d.y() * r.x()) / den;
      if (f < 0 || f >= 1 || g < 0 || g >= 1) continue;
      double t = (i + f) / k, u = (j + g) / k;
      for (int it = 0; it < 20; ++it) {
        const Vec2 F = a.eval(t) - b.eval(u);
        Mat2 J;
        J.col(0) = a.d1(t);
        J.col(1) = -b.d1(u);
        if (std::abs(J.determinant()) < 1e-300) break;
        const Vec2 step = J.inverse() * F;
        t = std::clamp(t - step.x(), 0.0, 1.0);
        u = std::clamp(u - step.y(), 0.0, 1.0);
        if (step.norm() < 1e-15) break;
      }
      at.push_back(0.5 * (a.eval(t) + b.eval(u)));
      params.push_back({t, u});
    }
  }
}

class Connector {
 public:
  Connector(const std::vector<CurveSpec>& specs, const ReferenceMesh& ref, bool boundary,
            const Tuning& tuning)
      : specs_(specs), ref_(ref), boundary_(boundary), tuning_(tuning) {
    net_.curves = build_curves(specs_);
  }

  CurveNetwork run() {
    if (boundary_) snap_to_boundary();
    merge_pinned_points();
    meet_other_curves();
    cross();
    if (boundary_) {
      find_wall_runs();
      mark_boundary_pins();
    }
    return std::move(net_);
  }

 private:
  double tol(const Vec2& x, double fraction) const { return fraction * element_size_at(ref_, x); }

  void move_point(int i, int q, const Vec2& to, const std::string& onto) {
    Vec2& x = specs_[i].points[q];
    if (x == to) return;
    net_.snaps.push_back(
        {specs_[i].id, q, Vec3(x.x(), x.y(), 0), Vec3(to.x(), to.y(), 0), (to - x).norm(), onto});
    x = to;
  }

  // Ends, corners and prescribed points near the boundary go onto it.
  void snap_to_boundary() {
    for (int i = 0; i < static_cast<int>(specs_.size()); ++i)
      for (int q : net_.curves[i].pinned) {
        const Vec2 x = specs_[i].points[q];
        const BoundaryPoint b = ref_.boundary.nearest(x);
        if (!(b.distance <= tol(b.x, tuning_.boundary_snap))) continue;
        move_point(i, q, b.x, "boundary");
        on_boundary_.push_back({i, q});
      }
    for (int i = 0; i < static_cast<int>(specs_.size()); ++i) rebuild(net_.curves, specs_, i);
  }

  bool is_on_boundary(const PointRef& r) const {
    return std::any_of(on_boundary_.begin(), on_boundary_.end(),
                       [&](const PointRef& b) { return b.curve == r.curve && b.point == r.point; });
  }

  // Pinned points of different curves close together become one: each goes
  // onto the first of them (boundary points first, then curve order), so
  // that a node pinned there serves all of them.
  void merge_pinned_points() {
    std::vector<PointRef> all;
    for (int i = 0; i < static_cast<int>(specs_.size()); ++i)
      for (int q : net_.curves[i].pinned) all.push_back({i, q});
    std::stable_sort(all.begin(), all.end(), [&](const PointRef& a, const PointRef& b) {
      return is_on_boundary(a) > is_on_boundary(b);
    });
    std::vector<char> moved(specs_.size(), 0);
    for (size_t k = 1; k < all.size(); ++k) {
      const PointRef& r = all[k];
      const Vec2 x = specs_[r.curve].points[r.point];
      for (size_t m = 0; m < k; ++m) {
        const PointRef& target = all[m];
        if (target.curve == r.curve) continue;
        const Vec2 y = specs_[target.curve].points[target.point];
        if ((y - x).norm() > tol(x, tuning_.junction_snap)) continue;
        if (x != y) {
          move_point(r.curve, r.point, y, specs_[target.curve].id);
          moved[r.curve] = 1;
        }
        ++net_.meetings;
        merged_.push_back(r);
        break;
      }
    }
    for (int i = 0; i < static_cast<int>(specs_.size()); ++i)
      if (moved[i]) rebuild(net_.curves, specs_, i);
  }

  // A pinned point on (or near) another curve, away from that curve's own
  // pins, is a T: the point goes onto that curve, which gets a pin there.
  void meet_other_curves() {
    struct Tee {
      PointRef end;
      int host;
    };
    std::vector<Tee> tees;
    for (int i = 0; i < static_cast<int>(specs_.size()); ++i)
      for (int q : net_.curves[i].pinned) {
        const Vec2 x = specs_[i].points[q];
        const double reach = tol(x, tuning_.junction_snap);
        for (int j = 0; j < static_cast<int>(specs_.size()); ++j) {
          if (j == i || near_a_pin(net_.curves[j], x, reach)) continue;
          if (closest_on(net_.curves[j], x, reach).distance <= reach) {
            tees.push_back({{i, q}, j});
            break;
          }
        }
      }
    // Twice: a curve moved onto its host may itself be a host.
    for (int pass = 0; pass < 2; ++pass) {
      for (const Tee& t : tees) {
        const Vec2 x = specs_[t.end.curve].points[t.end.point];
        const Closest c = closest_on(net_.curves[t.host], x, tol(x, tuning_.junction_snap));
        if (c.segment < 0) continue;
        move_point(t.end.curve, t.end.point, c.x, specs_[t.host].id);
        rebuild(net_.curves, specs_, t.end.curve);
      }
    }
    for (const Tee& t : tees) {
      const Vec2 x = specs_[t.end.curve].points[t.end.point];
      const Closest c = closest_on(net_.curves[t.host], x, tol(x, tuning_.junction_snap));
      if (c.segment < 0) continue;
      net_.curves[t.host].pins.push_back(meeting_pin(net_.curves[t.host], c.segment, c.t, x));
      ++net_.meetings;
    }
  }

  // Two curves crossing get a pin each at the crossing, unless a pin is
  // already there (a T or a shared point).
  void cross() {
    const int n = static_cast<int>(net_.curves.size());
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        Curve &a = net_.curves[i], &b = net_.curves[j];
        std::vector<CurvePin> pa, pb;
        for (int sa = 0; sa < a.num_segments(); ++sa)
          for (int sb = 0; sb < b.num_segments(); ++sb) {
            if (!a.segments[sa].bbox().intersects(b.segments[sb].bbox())) continue;
            std::vector<Vec2> at;
            std::vector<std::pair<double, double>> params;
            crossings(a.segments[sa], b.segments[sb], at, params);
            for (size_t k = 0; k < at.size(); ++k) {
              const double reach = tol(at[k], tuning_.junction_snap);
              const bool known = near_a_pin(a, at[k], reach) || near_a_pin(b, at[k], reach) ||
                                 std::any_of(pa.begin(), pa.end(), [&](const CurvePin& p) {
                                   return (p.x - at[k]).norm() <= reach;
                                 });
              if (known) continue;
              pa.push_back(meeting_pin(a, sa, params[k].first, at[k]));
              pb.push_back(meeting_pin(b, sb, params[k].second, at[k]));
            }
          }
        a.pins.insert(a.pins.end(), pa.begin(), pa.end());
        b.pins.insert(b.pins.end(), pb.begin(), pb.end());
        net_.meetings += static_cast<int>(pa.size());
      }
  }

  bool near_wall(const Vec2& x) const {
    const double d = ref_.boundary.nearest(x).distance;  // infinite away from every wall
    return std::isfinite(d) && d <= tol(x, tuning_.wall_tolerance);
  }

  Vec2 at_key(const Curve& c, double key) const {
    const int s = std::clamp(static_cast<int>(std::floor(key)), 0, c.num_segments() - 1);
    return c.segments[s].eval(key - s);
  }

  // Where between keys a (near the wall) and b (not) the curve leaves it.
  double leaves_wall(const Curve& c, double a, double b) const {
    for (int k = 0; k < 40; ++k) {
      const double m = 0.5 * (a + b);
      (near_wall(at_key(c, m)) ? a : b) = m;
    }
    return a;
  }

  // The key of a pin of c within the run [from, to] and within one element
  // size h along the curve of its end `end` (from or to), or NaN.
  double pin_near_end(const Curve& c, double from, double to, double end, double h) const {
    for (const CurvePin& pin : c.pins) {
      const double k = pin.segment + pin.t;
      if (k < from || k > to) continue;
      if (std::abs(c.arc(pin.segment, pin.t) - arc_at(c, end)) <= h) return k;
    }
    return std::numeric_limits<double>::quiet_NaN();
  }

  double arc_at(const Curve& c, double key) const {
    const int s = std::clamp(static_cast<int>(std::floor(key)), 0, c.num_segments() - 1);
    return c.arc(s, std::clamp(key - s, 0.0, 1.0));
  }

  // Stretches where a curve runs along the boundary: the boundary nodes
  // there interpolate it, and where it leaves the boundary is a pin, taken
  // by a boundary node (an end of the curve is a pin already).
  void find_wall_runs() {
    for (Curve& c : net_.curves) {
      std::vector<double> keys;
      std::vector<char> on;
      for (int s = 0; s < c.num_segments(); ++s) {
        const double len = c.arc_start[s + 1] - c.arc_start[s];
        const double h = element_size_at(ref_, c.segments[s].eval(0.5));
        const int k = clamped_int(std::ceil(8 * len / h), 4, 256);
        for (int i = 0; i < k; ++i) {
          keys.push_back(s + double(i) / k);
          on.push_back(near_wall(c.segments[s].eval(double(i) / k)));
        }
      }
      const double S = c.num_segments();
      keys.push_back(S);
      on.push_back(near_wall(at_key(c, S)));
      const int n = static_cast<int>(keys.size());
      for (int i = 0; i < n;) {
        if (!on[i]) {
          ++i;
          continue;
        }
        int j = i;
        while (j + 1 < n && on[j + 1]) ++j;
        const double from = i > 0 ? leaves_wall(c, keys[i], keys[i - 1]) : keys[i];
        const double to = j + 1 < n ? leaves_wall(c, keys[j], keys[j + 1]) : keys[j];
        i = j + 1;
        const double h = element_size_at(ref_, at_key(c, 0.5 * (from + to)));
        if (arc_at(c, to) - arc_at(c, from) < tuning_.wall_min_run * h) continue;
        // A curve leaving the wall at a corner (or an end) still runs close
        // to it a little way on: the run ends at that pin.
        const double from_pin = pin_near_end(c, from, to, from, h);
        const double to_pin = pin_near_end(c, from, to, to, h);
        const double run_from = std::isnan(from_pin) ? from : from_pin;
        const double run_to = std::isnan(to_pin) ? to : to_pin;
        c.wall_runs.push_back({run_from, run_to});
        for (const double key : {run_from, run_to}) {
          if (key <= 0 || key >= S) continue;  // an end of the curve, or where a closed one wraps
          const Vec2 x = ref_.boundary.nearest(at_key(c, key)).x;
          if (near_a_pin(c, x, tol(x, tuning_.junction_snap))) continue;
          const int s = std::min(static_cast<int>(std::floor(key)), c.num_segments() - 1);
          c.pins.push_back(meeting_pin(c, s, key - s, x));
        }
      }
    }
  }

  // Pins that are on the boundary are taken by boundary nodes.
  void mark_boundary_pins() {
    for (Curve& c : net_.curves)
      for (CurvePin& pin : c.pins) {
        const BoundaryPoint b = ref_.boundary.nearest(pin.x);
        if (!(b.distance <= 1e-9 * element_size_at(ref_, pin.x))) continue;
        pin.boundary_loop = b.loop;
        pin.boundary_s = b.s;
        ++net_.meetings;
      }
  }

  std::vector<CurveSpec> specs_;
  const ReferenceMesh& ref_;
  const bool boundary_;
  const Tuning& tuning_;
  CurveNetwork net_;
  std::vector<PointRef> on_boundary_, merged_;
};

}  // namespace

double element_size_at(const ReferenceMesh& ref, const Vec2& x) {
  const int f = ref.locator.locate(ref.mesh, x);
  if (f >= 0) {
    const Triangle& t = ref.mesh.triangles[f];
    return (ref.node_size[t[0]] + ref.node_size[t[1]] + ref.node_size[t[2]]) / 3.0;
  }
  const BoundaryPoint b = ref.boundary.nearest(x);
  if (b.node >= 0) return ref.node_size[b.node];
  return std::accumulate(ref.node_size.begin(), ref.node_size.end(), 0.0) / ref.num_nodes();
}

CurveNetwork connect_curves(const std::vector<CurveSpec>& specs, const ReferenceMesh& ref,
                            bool boundary, const Tuning& tuning) {
  return Connector(specs, ref, boundary, tuning).run();
}

}  // namespace ralign
