// Parametric cubic splines through a curve's points (section 4.1) and their
// segments as cubic Bezier curves (eq. 6).
//
// Convention (shared/bench/README.md): chord-length knots; an open curve is a
// natural cubic spline; a closed curve without corners is periodic through
// all points and back to the first; corners split a curve into pieces, each a
// natural spline with its own knots (a closed curve wraps around); two points
// make a straight segment.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "ralign/curve_spec.hpp"

namespace ralign {

// One spline segment Q_i(t) = a + b t + c t^2 + d t^3, t in [0, 1], from P_i to P_i+1.
struct CubicSegment {
  Vec2 a, b, c, d;

  Vec2 eval(double t) const { return a + t * (b + t * (c + t * d)); }
  Vec2 d1(double t) const { return b + t * (2.0 * c + 3.0 * t * d); }
  Vec2 d2(double t) const { return 2.0 * c + 6.0 * t * d; }
  // Control points u_0..u_3 of eq. (6).
  std::array<Vec2, 4> bezier() const;
  // Bounding box R_Qi of the control points: contains the segment (convex
  // hull property), padded by eval()'s rounding error so that every computed
  // point of the segment lies in it too.
  Box2 bbox() const;
  // Arc length over [t0, t1] (adaptive 8-point Gauss-Legendre quadrature,
  // ~1e-12 relative); negative if t1 < t0.
  double length(double t0 = 0.0, double t1 = 1.0) const;
  // Parameter of the point of the segment closest to p: the global minimum of
  // |Q(t) - p|^2 over [0, 1], endpoints included.
  double closest_t(const Vec2& p) const;
};

// A place of a curve that a mesh node must take: one of its own pinned
// points (an end, corner or prescribed point), or where another curve or
// the domain boundary meets it (curve_network.hpp). On the boundary its
// node is a boundary node, at arc boundary_s of loop boundary_loop.
struct CurvePin {
  int point = -1;  // the point index, or -1 for a meeting away from the curve's points
  int segment = 0;
  double t = 0;
  Vec2 x = Vec2::Zero();  // where the node goes (for a meeting, shared by every curve there)
  int boundary_loop = -1;
  double boundary_s = 0;
};

// A curve ready for alignment. Segment i runs from points[i] to
// points[(i + 1) % n]; an open curve with n points has n - 1 segments, a
// closed one n. Curve order is (segment, t), wrapping for closed curves.
struct Curve {
  std::string id;
  bool closed = false;
  std::vector<Vec2> points;
  std::vector<CubicSegment> segments;
  std::vector<double> arc_start;  // #segments + 1: arc length at the start of each segment
  std::vector<int> corners;       // sorted, unique
  std::vector<int> prescribed;    // sorted, unique
  // Point indices that must become mesh nodes: the ends of an open curve,
  // corners and prescribed points (sorted, unique).
  std::vector<int> pinned;
  // Every place that must be a node: first the pinned points in that
  // order, then the meetings with other curves and the boundary.
  std::vector<CurvePin> pins;
  // Stretches (curve keys segment + t, from < to) where the curve runs along
  // the domain boundary: boundary nodes interpolate them (curve_network.hpp).
  std::vector<std::pair<double, double>> wall_runs;

  int num_segments() const { return static_cast<int>(segments.size()); }
  double length() const { return arc_start.back(); }
  // Arc-length coordinate of (segment, t), 0 <= segment < num_segments()
  // (or segment == num_segments() with t == 0, giving length()).
  double arc(int segment, double t) const;
  // Union of the segments' control-point boxes: contains the curve.
  Box2 bbox() const;
};

// Builds the spline of a curve. Throws CurveError (via check_curves rules) on
// bad input; build_curves checks the whole document (unique ids) first.
Curve build_curve(const CurveSpec& spec);
std::vector<Curve> build_curves(const std::vector<CurveSpec>& specs);

}  // namespace ralign
