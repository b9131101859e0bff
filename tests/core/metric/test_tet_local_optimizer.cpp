#include <gtest/gtest.h>

#include <cmath>

#include "metric/tet_local_optimizer.hpp"
#include "tet_fixtures.hpp"

using namespace ralign;
using test::icosahedron_star;
using test::octahedron_star;

namespace {

int inverted(const TetLocalMesh& m, const Vec3& x) {
  int n = 0;
  for (int k = 0; k < m.size(); ++k) n += sigma(x, m.a[k], m.b[k], m.c[k]) <= 0;
  return n;
}

MoveSettings many(int iterations, int n = 1) {
  MoveSettings s;
  s.n = n;
  s.max_iterations = iterations;
  s.step_tolerance = 1e-12;
  return s;
}

// The star of the point (R, 0, 0) of the sphere |x| = R: a ring of six
// points on the sphere around it and an apex inside and outside.
TetLocalMesh sphere_star(double R) {
  std::vector<Vec3> ring;
  for (int k = 0; k < 6; ++k) {
    const double a = 0.35, b = 2 * M_PI * k / 6;
    ring.push_back(R * Vec3(std::cos(a), std::sin(a) * std::cos(b), std::sin(a) * std::sin(b)));
  }
  const Vec3 in(0.7 * R, 0, 0), out(1.3 * R, 0, 0), p(R, 0, 0);
  TetLocalMesh m;
  for (int k = 0; k < 6; ++k) {
    for (const Vec3& apex : {in, out}) {
      const Vec3 &a = ring[k], &b = ring[(k + 1) % 6];
      if (sigma(p, a, b, apex) > 0)
        m.add(a, b, apex);
      else
        m.add(b, a, apex);
    }
  }
  return m;
}

// Longitude u, latitude v on the sphere of radius R, with second derivatives.
ChartPoint sphere_chart(const Vec2& uv, double R, bool second) {
  const double cu = std::cos(uv.x()), su = std::sin(uv.x());
  const double cv = std::cos(uv.y()), sv = std::sin(uv.y());
  ChartPoint c;
  c.x = R * Vec3(cv * cu, cv * su, sv);
  c.xu = R * Vec3(-cv * su, cv * cu, 0);
  c.xv = R * Vec3(-sv * cu, -sv * su, cv);
  c.has_second = second;
  if (second) {
    c.xuu = R * Vec3(-cv * cu, -cv * su, 0);
    c.xuv = R * Vec3(sv * su, -sv * cu, 0);
    c.xvv = R * Vec3(-cv * cu, -cv * su, -sv);
  }
  return c;
}

}  // namespace

TEST(TetLocalOptimizer, MovesToTheCentreOfASymmetricStar) {
  for (const TetLocalMesh& m : {octahedron_star(), icosahedron_star()}) {
    for (int n : {1, 2}) {
      const TetMoveResult r = minimize_free(m, Vec3(0.2, -0.1, 0.15), many(30, n));
      EXPECT_LT(r.x.norm(), 1e-8) << "n " << n;
      EXPECT_FALSE(r.untangled);
      EXPECT_LT(r.iterations, 30);
    }
  }
}

TEST(TetLocalOptimizer, AFewStepsACallAndNeverWorse) {
  const TetLocalMesh m = icosahedron_star(0.1);
  const Vec3 x0(0.3, 0.2, -0.2);
  MoveSettings s;  // the default: three Newton steps
  const TetMoveResult r = minimize_free(m, x0, s);
  EXPECT_LE(r.iterations, 3);
  EXPECT_LT(r.value, objective_value(m, x0, 1, 0.0));
}

TEST(TetLocalOptimizer, UntanglesAStarWithOneInvertedTet) {
  const TetLocalMesh m = icosahedron_star(0.05);
  // Just outside the first face, near its centroid: only its tetrahedron is inverted.
  const Vec3 centroid = (m.a[0] + m.b[0] + m.c[0]) / 3;
  const Vec3 x0 = 1.05 * centroid;
  ASSERT_EQ(inverted(m, x0), 1);
  const TetMoveResult r = minimize_free(m, x0, many(20));
  EXPECT_TRUE(r.untangled);
  EXPECT_EQ(inverted(m, r.x), 0);
  EXPECT_GT(min_quality(m, r.x), 0.3);
  // Far outside, many inverted: untangled too, with more steps.
  const Vec3 far = 2.5 * m.a[3];
  ASSERT_GT(inverted(m, far), 3);
  const TetMoveResult f = minimize_free(m, far, many(60));
  EXPECT_TRUE(f.untangled);
  EXPECT_EQ(inverted(m, f.x), 0);
}

TEST(TetLocalOptimizer, NeverInvertsAValidStar) {
  // A star with a deep dent: vertex 0 of the icosahedron pushed close to the
  // centre, so the feasible region is small and the start is near its edge.
  TetLocalMesh m = icosahedron_star(0.0);
  const Vec3 dent = m.a[0];
  for (int k = 0; k < m.size(); ++k)
    for (Vec3* v : {&m.a[k], &m.b[k], &m.c[k]})
      if ((*v - dent).norm() < 1e-12) *v = 0.25 * dent;
  const Vec3 x0 = -0.05 * dent;
  ASSERT_EQ(inverted(m, x0), 0);
  for (int n : {1, 2, 4}) {
    const TetMoveResult r = minimize_free(m, x0, many(10, n));
    EXPECT_EQ(inverted(m, r.x), 0) << "n " << n;
    EXPECT_LE(r.value, objective_value(m, x0, n, 0.0));
  }
}

TEST(TetLocalOptimizer, TargetsBringTheNodeBackToItsReference) {
  const TetLocalMesh reference = icosahedron_star(0.15);
  TetLocalMesh m = reference;
  for (int k = 0; k < reference.size(); ++k)
    m.add_target(reference.a[k], reference.b[k], reference.c[k]);
  const TetMoveResult r = minimize_free(m, Vec3(0.1, 0.05, -0.08), many(30, 2));
  EXPECT_LT(r.x.norm(), 1e-8);
  EXPECT_NEAR(r.value, m.size(), 1e-9);
}

TEST(TetLocalOptimizer, StaysOnASphereAndFindsItsConstrainedMinimum) {
  const double R = 0.8;
  const TetLocalMesh m = sphere_star(R);
  for (bool second : {true, false}) {
    auto chart = [&](const Vec2& uv) { return sphere_chart(uv, R, second); };
    const TetSurfaceMoveResult r = minimize_on_surface(m, chart, Vec2(0.12, -0.08), many(40));
    EXPECT_NEAR(r.x.norm(), R, 1e-12 * R);
    EXPECT_LT((r.x - chart(r.uv).x).norm(), 1e-15);
    // By symmetry the minimum on the sphere is the star's own point.
    EXPECT_LT(r.uv.norm(), 1e-7) << (second ? "Newton" : "Gauss-Newton");
    const ChartPoint c = chart(r.uv);
    const Vec3 g = objective(m, c.x, 1, 0.0).gradient;
    EXPECT_LT(std::abs(g.dot(c.xu.normalized())) + std::abs(g.dot(c.xv.normalized())),
              1e-6 * g.norm());
  }
}

TEST(TetLocalOptimizer, UntanglesOnTheSphere) {
  const double R = 0.8;
  const TetLocalMesh m = sphere_star(R);
  auto chart = [&](const Vec2& uv) { return sphere_chart(uv, R, true); };
  const Vec2 uv0(0.45, 0.1);  // past the ring: tangled
  ASSERT_GT(inverted(m, chart(uv0).x), 0);
  const TetSurfaceMoveResult r = minimize_on_surface(m, chart, uv0, many(40));
  EXPECT_TRUE(r.untangled);
  EXPECT_EQ(inverted(m, r.x), 0);
  EXPECT_NEAR(r.x.norm(), R, 1e-12 * R);
}

TEST(TetLocalOptimizer, StaysInAPlane) {
  const TetLocalMesh m = icosahedron_star(0.1);
  const Vec3 o(0, 0, 0.1), e1 = Vec3(1, 1, 0).normalized(), e2 = Vec3(-1, 1, 0).normalized();
  auto plane = [&](const Vec2& uv) {
    ChartPoint c;
    c.x = o + uv.x() * e1 + uv.y() * e2;
    c.xu = e1, c.xv = e2;
    c.has_second = true;  // all zero
    return c;
  };
  const TetSurfaceMoveResult r = minimize_on_surface(m, plane, Vec2(0.2, -0.3), many(30, 2));
  EXPECT_LT(std::abs(r.x.z() - 0.1), 1e-12);
  const Vec3 g = objective(m, r.x, 2, 0.0).gradient;
  EXPECT_LT(std::abs(g.dot(e1)) + std::abs(g.dot(e2)), 1e-7 * g.norm());
  // Better than anywhere else in the plane nearby.
  for (int k = 0; k < 8; ++k) {
    const Vec3 y = r.x + 0.01 * (std::cos(k) * e1 + std::sin(k) * e2);
    EXPECT_GT(objective_value(m, y, 2, 0.0), r.value);
  }
}

TEST(TetLocalOptimizer, StaysOnALineAndOnACircleWithinBounds) {
  const TetLocalMesh m = octahedron_star();
  const Vec3 o(0.0, 0.03, 0.05), d = Vec3(1, 2, 0.5).normalized();
  auto line = [&](double t) {
    CurveChartPoint c;
    c.x = o + t * d;
    c.xt = d;
    c.has_second = true;
    return c;
  };
  const TetCurveMoveResult r = minimize_on_curve(m, line, 0.3, -0.5, 0.5, many(30));
  EXPECT_LT(((r.x - o) - (r.x - o).dot(d) * d).norm(), 1e-12);
  EXPECT_LT(std::abs(objective(m, r.x, 1, 0.0).gradient.dot(d)), 1e-6);
  // A bound the minimum lies beyond: the node stops at it.
  const TetCurveMoveResult b = minimize_on_curve(m, line, 0.3, 0.2, 0.5, many(30));
  EXPECT_DOUBLE_EQ(b.t, 0.2);
  // A circle of radius 0.2 about the z axis at height 0.05.
  auto circle = [&](double t) {
    CurveChartPoint c;
    c.x = Vec3(0.2 * std::cos(t), 0.2 * std::sin(t), 0.05);
    c.xt = Vec3(-0.2 * std::sin(t), 0.2 * std::cos(t), 0);
    c.xtt = Vec3(-0.2 * std::cos(t), -0.2 * std::sin(t), 0);
    c.has_second = true;
    return c;
  };
  const TetCurveMoveResult q = minimize_on_curve(m, circle, 0.3, -M_PI, M_PI, many(30));
  EXPECT_NEAR(q.x.head<2>().norm(), 0.2, 1e-12);
  EXPECT_EQ(q.x.z(), 0.05);
  // The octahedron's symmetry: the best points of the circle face its vertices.
  EXPECT_NEAR(std::remainder(q.t, M_PI / 2), 0.0, 1e-6);
}
