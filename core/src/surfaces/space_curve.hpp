// Cubic splines in space through a polyline's points, the 3-D sibling of
// spline.hpp, with its convention (shared/bench/README.md): chord-length
// knots; an open curve is a natural spline; a closed curve without corners
// is periodic through all its points and back to the first; corners split a
// curve into pieces, each a natural spline with its own knots (a closed
// curve wraps around); two points make a straight segment. The feature
// curves of a smooth surface are such curves, and their segments are the
// surface's patch borders along the features (smooth_surface.hpp).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "ralign/types.hpp"

namespace ralign {

// One segment Q(t) = a + b t + c t^2 + d t^3, t in [0, 1].
struct CubicSegment3 {
  Vec3 a, b, c, d;

  Vec3 eval(double t) const { return a + t * (b + t * (c + t * d)); }
  Vec3 d1(double t) const { return b + t * (2.0 * c + 3.0 * t * d); }
  Vec3 d2(double t) const { return 2.0 * c + 6.0 * t * d; }
  // Bezier control points (the paper's eq. 6); the last is a + b + c + d.
  std::array<Vec3, 4> bezier() const;
  static CubicSegment3 from_bezier(const std::array<Vec3, 4>& u);
  // Control-point box (convex hull property), padded by eval()'s rounding.
  Box3 bbox() const;
  // Arc length over [t0, t1] (adaptive Gauss-Legendre, ~1e-12 relative).
  double length(double t0 = 0.0, double t1 = 1.0) const;
  // Parameter of the segment's point nearest to p: the global minimum of
  // |Q(t) - p|^2 over [0, 1], ends included.
  double closest_t(const Vec3& p) const;
};

struct CurveHit {
  int segment = -1;
  double t = 0;
  Vec3 point = Vec3::Zero();
  double distance = 0;
};

// Segment i runs from points[i] to points[(i + 1) % n]: n - 1 segments when
// open, n when closed.
struct SpaceCurve {
  bool closed = false;
  std::vector<Vec3> points;
  std::vector<CubicSegment3> segments;
  std::vector<double> arc_start;  // #segments + 1: arc length at each segment's start
  std::vector<int> corners;       // point indices, ascending

  int num_segments() const { return static_cast<int>(segments.size()); }
  double length() const { return arc_start.back(); }
  Vec3 eval(int segment, double t) const { return segments[segment].eval(t); }
  // Bezier control points of a segment, its ends exactly its two points.
  std::array<Vec3, 4> bezier(int segment) const;
  // Arc-length coordinate of (segment, t).
  double arc(int segment, double t) const;
  Box3 bbox() const;
  // The curve's point nearest to p (the first segment of a tie).
  CurveHit closest(const Vec3& p) const;
};

// Throws CurveError naming `name` for fewer than two points (three if
// closed), a point that repeats the previous one (closer than 1e-12 of the
// curve's size), a point that is not finite, or a corner out of range.
SpaceCurve build_space_curve(const std::vector<Vec3>& points, bool closed,
                             const std::vector<int>& corners, const std::string& name = "curve");

}  // namespace ralign
