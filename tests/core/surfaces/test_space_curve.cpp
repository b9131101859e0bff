#include <gtest/gtest.h>

#include <cmath>

#include "ralign/errors.hpp"
#include "ralign/spline.hpp"
#include "surfaces/space_curve.hpp"

using namespace ralign;

namespace {

std::vector<Vec3> helix(int n, double turns) {
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * turns * i / (n - 1);
    p.emplace_back(std::cos(a), std::sin(a), 0.3 * a);
  }
  return p;
}

std::vector<Vec3> circle(int n, double r) {
  std::vector<Vec3> p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * (i + 0.2 * std::sin(3.0 * i)) / n;  // uneven spacing
    p.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
  }
  return p;
}

// Value, slope and curvature in the chord-length parameter agree where
// segment i ends and segment j starts (C2), up to rounding.
void expect_c2(const SpaceCurve& c, int i, int j) {
  const CubicSegment3 &s = c.segments[i], &r = c.segments[j];
  const double hi = (c.points[(i + 1) % c.points.size()] - c.points[i]).norm();
  const double hj = (c.points[(j + 1) % c.points.size()] - c.points[j]).norm();
  EXPECT_LT((s.eval(1) - r.eval(0)).norm(), 1e-14);
  EXPECT_LT((s.d1(1) / hi - r.d1(0) / hj).norm(), 1e-12) << i << " " << j;
  EXPECT_LT((s.d2(1) / (hi * hi) - r.d2(0) / (hj * hj)).norm(), 1e-10) << i << " " << j;
}

}  // namespace

TEST(SpaceCurve, NaturalSplineInterpolatesWithC2JointsAndNaturalEnds) {
  const std::vector<Vec3> p = helix(9, 1.2);
  const SpaceCurve c = build_space_curve(p, false, {});
  ASSERT_EQ(c.num_segments(), 8);
  for (int i = 0; i < 8; ++i) {
    EXPECT_LT((c.eval(i, 0) - p[i]).norm(), 1e-15);
    EXPECT_LT((c.eval(i, 1) - p[i + 1]).norm(), 1e-14);
  }
  for (int i = 0; i + 1 < 8; ++i) expect_c2(c, i, i + 1);
  EXPECT_LT(c.segments[0].d2(0).norm(), 1e-13);
  EXPECT_LT(c.segments[7].d2(1).norm(), 1e-12);
}

TEST(SpaceCurve, PeriodicSplineClosesC2AndConvergesToACircle) {
  const double r = 0.7;
  double previous = 0;
  for (int n : {32, 64}) {
    const SpaceCurve c = build_space_curve(circle(n, r), true, {});
    ASSERT_EQ(c.num_segments(), n);
    for (int i = 0; i < n; ++i) expect_c2(c, i, (i + 1) % n);
    double error = 0;
    for (int i = 0; i < n; ++i)
      for (int k = 1; k < 8; ++k) error = std::max(error, std::abs(c.eval(i, k / 8.0).norm() - r));
    EXPECT_NEAR(c.length(), 2 * M_PI * r, 2 * M_PI * error);
    if (n == 32) {
      EXPECT_LT(error, 1e-4 * r);
    } else {
      EXPECT_LT(error, previous / 8);  // fourth order
    }
    previous = error;
  }
}

TEST(SpaceCurve, CornersBreakTheSplineIntoNaturalPieces) {
  std::vector<Vec3> p = helix(10, 1.0);
  const SpaceCurve c = build_space_curve(p, false, {4});
  // At the corner both sides are natural ends: no curvature, a kink allowed.
  EXPECT_LT(c.segments[3].d2(1).norm(), 1e-12);
  EXPECT_LT(c.segments[4].d2(0).norm(), 1e-12);
  expect_c2(c, 2, 3);
  expect_c2(c, 5, 6);
  // A piece depends only on its own points.
  const SpaceCurve head = build_space_curve({p.begin(), p.begin() + 5}, false, {});
  for (int i = 0; i < 4; ++i) EXPECT_LT((head.eval(i, 0.37) - c.eval(i, 0.37)).norm(), 1e-14);
  // Closed with corners: the pieces wrap past the last point.
  const SpaceCurve loop = build_space_curve(circle(12, 1.0), true, {2, 8});
  EXPECT_LT(loop.segments[1].d2(1).norm(), 1e-12);
  EXPECT_LT(loop.segments[2].d2(0).norm(), 1e-12);
  expect_c2(loop, 11, 0);  // inside the piece 8 .. 2
}

TEST(SpaceCurve, AgreesWithThePlaneSpline) {
  for (bool closed : {false, true}) {
    for (const std::vector<int>& corners : {std::vector<int>{}, std::vector<int>{3}}) {
      const std::vector<Vec3> p = circle(9, 2.0);
      CurveSpec spec;
      spec.id = "plane";
      spec.closed = closed;
      spec.corners = corners;
      for (const Vec3& q : p) spec.points.push_back(q.head<2>());
      const Curve plane = build_curve(spec);
      const SpaceCurve space = build_space_curve(p, closed, corners);
      ASSERT_EQ(space.num_segments(), plane.num_segments());
      for (int i = 0; i < space.num_segments(); ++i) {
        for (double t : {0.0, 0.3, 0.8, 1.0}) {
          const Vec3 q = space.eval(i, t);
          EXPECT_LT((q.head<2>() - plane.segments[i].eval(t)).norm(), 1e-13);
          EXPECT_EQ(q.z(), 0.0);
        }
      }
      EXPECT_NEAR(space.length(), plane.length(), 1e-12);
    }
  }
}

TEST(SpaceCurve, TwoPointsAndStraightPointsGiveAStraightLine) {
  const SpaceCurve two = build_space_curve({Vec3(0, 0, 0), Vec3(1, 2, 2)}, false, {});
  EXPECT_NEAR(two.length(), 3.0, 1e-14);
  EXPECT_LT((two.eval(0, 0.5) - Vec3(0.5, 1, 1)).norm(), 1e-15);
  // Unevenly spaced points on a line: chord-length knots reproduce the line
  // with a uniform speed (the control points at thirds).
  const SpaceCurve line = build_space_curve(
      {Vec3(0, 0, 0), Vec3(0.1, 0.2, 0.2), Vec3(1, 2, 2), Vec3(1.5, 3, 3)}, false, {});
  for (int i = 0; i < 3; ++i) {
    const auto u = line.bezier(i);
    EXPECT_LT((u[1] - (2 * u[0] + u[3]) / 3).norm(), 1e-14);
    EXPECT_LT((u[2] - (u[0] + 2 * u[3]) / 3).norm(), 1e-14);
  }
}

TEST(SpaceCurve, BezierFormIsTheSameCurve) {
  const SpaceCurve c = build_space_curve(helix(7, 0.8), false, {});
  for (int i = 0; i < c.num_segments(); ++i) {
    const CubicSegment3 s = CubicSegment3::from_bezier(c.bezier(i));
    for (double t : {0.0, 0.2, 0.6, 1.0}) EXPECT_LT((s.eval(t) - c.eval(i, t)).norm(), 1e-14);
    const Box3 box = c.segments[i].bbox();
    for (int k = 0; k <= 50; ++k) EXPECT_TRUE(box.contains(c.eval(i, k / 50.0)));
  }
}

TEST(SpaceCurve, ClosestPointIsTheGlobalNearest) {
  const SpaceCurve c = build_space_curve(helix(13, 2.0), false, {});
  for (int k = 0; k < 20; ++k) {
    const Vec3 p(1.5 * std::sin(k), 1.5 * std::cos(2.0 * k), 0.2 * k);
    const CurveHit h = c.closest(p);
    // Brute force over dense samples never does better.
    double brute = std::numeric_limits<double>::infinity();
    for (int i = 0; i < c.num_segments(); ++i)
      for (int s = 0; s <= 400; ++s) brute = std::min(brute, (c.eval(i, s / 400.0) - p).norm());
    EXPECT_LE(h.distance, brute + 1e-15);
    EXPECT_NEAR(h.distance, (h.point - p).norm(), 1e-15);
    // At an interior minimum the offset is normal to the curve.
    if (h.t > 1e-9 && h.t < 1 - 1e-9) {
      const Vec3 tangent = c.segments[h.segment].d1(h.t).normalized();
      EXPECT_LT(std::abs(tangent.dot(p - h.point)), 1e-12 * (1 + h.distance));
    }
  }
}

TEST(SpaceCurve, RefusesBadPolylinesNamingThem) {
  EXPECT_THROW(build_space_curve({Vec3(0, 0, 0)}, false, {}, "edge"), CurveError);
  EXPECT_THROW(build_space_curve({Vec3(0, 0, 0), Vec3(1, 0, 0)}, true, {}, "loop"), CurveError);
  try {
    build_space_curve({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0)}, false, {}, "feature 4");
    FAIL();
  } catch (const CurveError& e) {
    EXPECT_STREQ(e.what(), "feature 4: points 1 and 2 coincide");
  }
  EXPECT_THROW(build_space_curve({Vec3(0, 0, 0), Vec3(1, 0, 0)}, false, {5}), CurveError);
}
