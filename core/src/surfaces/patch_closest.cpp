#include "surfaces/patch_closest.hpp"

#include <cmath>
#include <limits>

#include "surfaces/space_curve.hpp"

namespace ralign {
namespace {

constexpr double kSnap = 1e-13;     // a coordinate this far below 0 is on the border
constexpr double kLeave = -0.25;    // a coordinate below this: the iterate has left
constexpr double kMaxStep = 0.5;    // parameter units: Newton steps no longer than this
constexpr double kNearStep = 1e-4;  // Newton steps shorter than this are near the minimum

PatchHit hit_at(const BezierTriangle& patch, const Vec3& x, double u, double v) {
  PatchHit h;
  h.u = u, h.v = v;
  h.point = patch.point(u, v);
  h.d2 = (h.point - x).squaredNorm();
  return h;
}

// The Newton (or, where the Hessian of |P - x|^2 / 2 is not positive
// definite, Gauss-Newton) step at (u, v); `newton` says which.
Vec2 newton_step(const PatchDerivatives& d, const Vec3& x, bool& newton) {
  const Vec3 r = d.x - x;
  const Vec2 g(d.xu.dot(r), d.xv.dot(r));
  Mat2 H;
  H << d.xu.dot(d.xu) + d.xuu.dot(r), d.xu.dot(d.xv) + d.xuv.dot(r), d.xu.dot(d.xv) + d.xuv.dot(r),
      d.xv.dot(d.xv) + d.xvv.dot(r);
  newton = H(0, 0) > 0 && H.determinant() > 0;
  if (!newton) H << d.xu.dot(d.xu), d.xu.dot(d.xv), d.xu.dot(d.xv), d.xv.dot(d.xv);
  Vec2 s = -H.inverse() * g;
  if (!s.allFinite()) s = -g, newton = false;
  if (s.norm() > kMaxStep) s *= kMaxStep / s.norm();
  return s;
}

PatchHit snapped(const BezierTriangle& patch, const Vec3& x, PatchHit h) {
  const Vec3 b = barycentric(h.u, h.v);
  h.inside = b.minCoeff() >= -kSnap;
  if (h.inside && b.minCoeff() < 0) {
    const Vec3 c = b.cwiseMax(0.0) / b.cwiseMax(0.0).sum();
    h = hit_at(patch, x, c[0], c[1]);
    h.inside = true;
  }
  return h;
}

// Parameters of the point at t along border k (from vertex k+1 to k+2).
Vec2 border_uv(int k, double t) {
  Vec3 b = Vec3::Zero();
  b[(k + 1) % 3] = 1.0 - t;
  b[(k + 2) % 3] = t;
  return b.head<2>();
}

}  // namespace

PatchHit newton_nearest(const BezierTriangle& patch, const Vec3& x, double u0, double v0) {
  PatchHit h = hit_at(patch, x, u0, v0);
  double previous = std::numeric_limits<double>::infinity();
  for (int it = 0; it < 50; ++it) {
    bool newton = false;
    const Vec2 s = newton_step(patch.derivatives(h.u, h.v), x, newton);
    const double length = s.norm();
    if (newton && length < kNearStep) {
      // Close to the minimum the squared distance changes less than its
      // rounding, so full Newton steps are taken while they still contract.
      if (length >= previous) break;
      h = hit_at(patch, x, h.u + s.x(), h.v + s.y());
      previous = length;
      if (length <= 1e-16) break;
      continue;
    }
    double alpha = 1.0;
    PatchHit next;
    bool moved = false;
    for (int k = 0; k < 30 && !moved; ++k, alpha *= 0.5) {
      next = hit_at(patch, x, h.u + alpha * s.x(), h.v + alpha * s.y());
      moved = next.d2 <= h.d2;
    }
    if (!moved) break;
    h = next;
    if (barycentric(h.u, h.v).minCoeff() < kLeave) break;
  }
  return snapped(patch, x, h);
}

PatchHit nearest_on_patch(const BezierTriangle& patch, const Vec3& x) {
  // Start from the best point of the degree-4 lattice (15 points).
  double u0 = 1.0 / 3, v0 = 1.0 / 3, best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 4; ++i) {
    for (int j = 0; i + j <= 4; ++j) {
      const double d2 = (patch.point(i / 4.0, j / 4.0) - x).squaredNorm();
      if (d2 < best) best = d2, u0 = i / 4.0, v0 = j / 4.0;
    }
  }
  const PatchHit inner = newton_nearest(patch, x, u0, v0);
  if (inner.inside) return inner;
  PatchHit out;
  out.d2 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double t = CubicSegment3::from_bezier(patch.edge(k)).closest_t(x);
    const Vec2 uv = border_uv(k, t);
    const PatchHit h = hit_at(patch, x, uv.x(), uv.y());
    if (h.d2 < out.d2) out = h;
  }
  out.inside = true;
  return out;
}

}  // namespace ralign
