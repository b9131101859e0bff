// The search along a segment (eq. 7) and the admissibility test (section 4.2).
#include <gtest/gtest.h>

#include <cmath>

#include "curves/curve_search.hpp"

using namespace ralign;

namespace {

// One triangle (x, (0, 0), (1, 0)): x above the base is valid, and the
// equilateral place is (0.5, sqrt(3)/2), where sigma = 1.
LocalMesh one_triangle() {
  LocalMesh m;
  m.a = {Vec2(0, 0)};
  m.b = {Vec2(1, 0)};
  return m;
}

// The straight segment from p to q.
CubicSegment line(const Vec2& p, const Vec2& q) {
  CubicSegment s;
  s.a = p;
  s.b = q - p;
  s.c = s.d = Vec2::Zero();
  return s;
}

}  // namespace

TEST(CurveSearch, MinimumOnASegmentIsTheEquilateralPlace) {
  const SegmentMinimum m =
      minimize_on_segment(one_triangle(), line({0.5, 0.2}, {0.5, 3.0}), 0, 1, 1, 1e-2, 8);
  EXPECT_NEAR(m.x.y(), std::sqrt(3.0) / 2, 1e-3);
}

// The refinement around the best admissible sample must stay admissible:
// here the unconstrained minimum (sigma = 1) lies outside sigma > 1.5, and
// a refinement that ignored epsilon went there, so the segment's admissible
// sample was thrown away with it.
TEST(CurveSearch, RefinementKeepsToTheAdmissiblePlaces) {
  const LocalMesh local = one_triangle();
  const double eps = 1.5;
  const SegmentMinimum m =
      minimize_on_segment(local, line({0.5, 0.2}, {0.5, 3.0}), 0, 1, 1, 1e-2, 8, eps);
  ASSERT_TRUE(std::isfinite(m.value));
  EXPECT_GT(min_sigma(local, m.x), eps);
  EXPECT_TRUE(admissible(local, m.x, eps));
  // The best admissible place is near the admissible set's edge, sigma = 1.5
  // (height 1.5 sqrt(3) / 2 = 1.299), not at the first sample above it (1.4).
  EXPECT_LT(m.x.y(), 1.34);
}

// On a surface the local mesh carries a metric L (det L > 1 on a slope):
// sigma is measured on the surface, and so must be the test against the
// epsilon scaled by the surface's sigma scale.
TEST(CurveSearch, AdmissibilityUsesTheSurfaceMetric) {
  LocalMesh sloped = one_triangle();
  const double c = 0.5;  // cos of a 60-degree slope across the base
  Mat2 M;                // the triangle's plane -> the plane of the curves
  M << 1, 0, 0, c;
  sloped.add_metric(M.inverse());
  const Vec2 x(0.5, 0.5);
  const double plane_sigma = 0.5 * 2 / std::sqrt(3.0), surface_sigma = min_sigma(sloped, x);
  ASSERT_NEAR(surface_sigma, plane_sigma / c, 1e-12);
  const double eps = 0.5 * (plane_sigma + surface_sigma);
  EXPECT_TRUE(admissible(sloped, x, eps));
  EXPECT_FALSE(admissible(sloped, x, 1.01 * surface_sigma));
}
