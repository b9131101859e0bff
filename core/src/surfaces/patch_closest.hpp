// The point of one PN patch nearest to a point in space: Newton's method on
// |P(u, v) - x|^2 / 2 in the patch parameters, and the constrained minimum
// over the closed triangle.
#pragma once

#include "surfaces/pn_triangle.hpp"

namespace ralign {

struct PatchHit {
  double u = 0, v = 0;  // w = 1 - u - v
  Vec3 point = Vec3::Zero();
  double d2 = 0;        // |point - x|^2
  bool inside = false;  // (u, v) in the closed triangle (snapped onto it when within 1e-13)
};

// Newton's method from (u0, v0) on the patch's polynomial, which extends
// past the triangle: full Newton steps where the Hessian of the squared
// distance is positive definite, Gauss-Newton ones elsewhere, halved until
// the distance falls. Stops at convergence, or once a barycentric
// coordinate is below -0.25 (the nearest point is beyond that border).
PatchHit newton_nearest(const BezierTriangle& patch, const Vec3& x, double u0, double v0);

// The nearest point of the patch over its closed triangle: Newton from the
// best point of a small lattice, and when it leaves the triangle the best
// point of the three border cubics.
PatchHit nearest_on_patch(const BezierTriangle& patch, const Vec3& x);

// The barycentric coordinates (u, v, 1 - u - v).
inline Vec3 barycentric(double u, double v) { return Vec3(u, v, 1.0 - u - v); }

}  // namespace ralign
