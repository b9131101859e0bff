#include <gtest/gtest.h>

#include <cmath>

#include "metric/tet_objective.hpp"
#include "tet_fixtures.hpp"

using namespace ralign;
using test::icosahedron_star;
using test::octahedron_star;

namespace {

void expect_derivatives(const TetLocalMesh& m, const Vec3& x, int n, double delta) {
  const TetObjectiveValue v = objective(m, x, n, delta);
  ASSERT_TRUE(std::isfinite(v.value));
  EXPECT_NEAR(v.value, objective_value(m, x, n, delta), 1e-13 * v.value);
  const double h = 1e-6;
  const double gscale = v.gradient.norm() + v.value;
  const double hscale = v.hessian.norm() + v.value;
  for (int i = 0; i < 3; ++i) {
    Vec3 e = Vec3::Zero();
    e[i] = h;
    const double fd =
        (objective_value(m, x + e, n, delta) - objective_value(m, x - e, n, delta)) / (2 * h);
    EXPECT_NEAR(v.gradient[i], fd, 1e-7 * gscale) << "gradient " << i << " n " << n;
    const Vec3 gd =
        (objective(m, x + e, n, delta).gradient - objective(m, x - e, n, delta).gradient) / (2 * h);
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(v.hessian(j, i), gd[j], 1e-7 * hscale) << "hessian " << j << i << " n " << n;
  }
  EXPECT_LT((v.hessian - v.hessian.transpose()).norm(), 1e-12 * hscale);
}

// Targets: the star's tetrahedra as they are in `reference`, seen from its origin.
TetLocalMesh with_targets(TetLocalMesh m, const TetLocalMesh& reference) {
  for (int k = 0; k < reference.size(); ++k)
    m.add_target(reference.a[k], reference.b[k], reference.c[k]);
  return m;
}

}  // namespace

TEST(TetObjective, RegularTetIsTheIdeal) {
  TetLocalMesh m;
  const TetMesh r = test::regular_tet();
  m.add(r.nodes[1], r.nodes[2], r.nodes[3]);
  const Vec3 x = r.nodes[0];
  EXPECT_NEAR(sigma(x, m.a[0], m.b[0], m.c[0]), 1.0, 1e-15);
  EXPECT_NEAR(min_sigma(m, x), 1.0, 1e-15);
  EXPECT_NEAR(sigma_scale(m, x), 1.0, 1e-15);
  EXPECT_NEAR(min_quality(m, x), 1.0, 1e-15);
  for (int n : {1, 2, 4}) EXPECT_NEAR(objective_value(m, x, n, 0.0), 1.0, 1e-15);
}

TEST(TetObjective, InvariantUnderScaleTurnAndShift) {
  const TetLocalMesh m = icosahedron_star(0.1);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(1.1, Vec3(-1, 2, 0.5).normalized()).toRotationMatrix();
  const double s = 250.0;
  const Vec3 shift(3, -7, 11);
  TetLocalMesh moved;
  for (int k = 0; k < m.size(); ++k)
    moved.add(s * R * m.a[k] + shift, s * R * m.b[k] + shift, s * R * m.c[k] + shift);
  const Vec3 x(0.05, -0.1, 0.02);
  const Vec3 y = s * R * x + shift;
  for (int n : {1, 2}) {
    EXPECT_NEAR(objective_value(moved, y, n, 0.0), objective_value(m, x, n, 0.0),
                1e-12 * objective_value(m, x, n, 0.0));
  }
  EXPECT_NEAR(sigma_scale(moved, y), s * s * s * sigma_scale(m, x), 1e-9 * s * s * s);
  EXPECT_NEAR(min_quality(moved, y), min_quality(m, x), 1e-13);
}

TEST(TetObjective, GradientAndHessianMatchFiniteDifferences) {
  const TetLocalMesh star = icosahedron_star(0.12);
  const TetLocalMesh targeted = with_targets(icosahedron_star(0.12), icosahedron_star(0.0));
  const Vec3 valid(0.08, -0.05, 0.1);
  const Vec3 tangled(1.3, 0.2, -0.3);  // outside the star: some tetrahedra inverted
  for (const TetLocalMesh* m : {&star, &targeted}) {
    ASSERT_GT(min_sigma(*m, valid), 0.0);
    ASSERT_LT(min_sigma(*m, tangled), 0.0);
    const double delta = choose_delta(min_sigma(*m, tangled), sigma_scale(*m, tangled), 1e-3);
    ASSERT_GT(delta, 0.0);
    for (int n : {1, 2, 4}) {
      expect_derivatives(*m, valid, n, 0.0);
      expect_derivatives(*m, valid, n, 0.1 * delta);
      expect_derivatives(*m, tangled, n, delta);
    }
  }
}

TEST(TetObjective, SymmetricStarIsStationaryAtItsCentre) {
  for (const TetLocalMesh& m : {octahedron_star(), icosahedron_star()}) {
    const Vec3 o = Vec3::Zero();
    for (int n : {1, 2}) {
      const TetObjectiveValue v = objective(m, o, n, 0.0);
      EXPECT_LT(v.gradient.norm(), 1e-12 * v.value);
      const Eigen::SelfAdjointEigenSolver<Mat3> eig(v.hessian);
      EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
      for (int k = 0; k < 12; ++k) {
        const Vec3 d = Vec3(std::sin(k + 1.0), std::cos(2.0 * k), std::sin(3.0 * k + 0.5));
        EXPECT_GT(objective_value(m, 0.05 * d.normalized(), n, 0.0), v.value);
      }
    }
  }
}

TEST(TetObjective, TargetsMakeTheReferenceTheMinimum) {
  const TetLocalMesh reference = icosahedron_star(0.15);
  const TetLocalMesh m = with_targets(reference, reference);
  const Vec3 o = Vec3::Zero();
  // S = I in every tetrahedron: each term is 1, and no move does better.
  EXPECT_NEAR(objective_value(m, o, 1, 0.0), m.size(), 1e-12);
  EXPECT_NEAR(min_quality(m, o), 1.0, 1e-12);
  EXPECT_LT(objective(m, o, 2, 0.0).gradient.norm(), 1e-11);
  // Without targets the jittered star wants its node elsewhere.
  EXPECT_GT(objective(reference, o, 1, 0.0).gradient.norm(), 1e-2);
}

TEST(TetObjective, FlatReferenceGetsTheRegularTarget) {
  TetLocalMesh m;
  m.add_target(Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0));  // flat
  const TetMesh r = test::regular_tet();
  const double s = std::sqrt(4.0 / 3.0);  // the regular tet with the same mean squared edge
  m.add(s * r.nodes[1], s * r.nodes[2], s * r.nodes[3]);
  EXPECT_NEAR(objective_value(m, Vec3::Zero(), 1, 0.0), 1.0, 1e-14);
  EXPECT_NEAR(min_sigma(m, Vec3::Zero()), 1.0, 1e-14);
}

TEST(TetObjective, BarrierAndValidityVariants) {
  const TetLocalMesh m = icosahedron_star(0.05);
  const Vec3 tangled(1.4, 0, 0);
  ASSERT_LT(min_sigma(m, tangled), 0.0);
  EXPECT_TRUE(std::isinf(objective_value(m, tangled, 1, 0.0)));
  const double delta = choose_delta(min_sigma(m, tangled), sigma_scale(m, tangled), 1e-3);
  EXPECT_TRUE(std::isfinite(objective_value(m, tangled, 1, delta)));
  EXPECT_TRUE(std::isinf(objective_value_if_valid(m, tangled, 1, delta)));
  const Vec3 x(0.1, 0.1, 0);
  const double smin = min_sigma(m, x);
  EXPECT_EQ(choose_delta(smin, sigma_scale(m, x), 1e-3), 0.0);  // valid: the pure barrier
  EXPECT_TRUE(std::isfinite(objective_value_if_above(m, x, 1, 0.0, 0.99 * smin)));
  EXPECT_TRUE(std::isinf(objective_value_if_above(m, x, 1, 0.0, smin)));
  EXPECT_EQ(objective_value_if_valid(m, x, 2, 0.0), objective_value(m, x, 2, 0.0));
  // delta > 0 lowers every term (h(sigma) > sigma) and the barrier value tends to it.
  EXPECT_LT(objective_value(m, x, 1, 1e-3), objective_value(m, x, 1, 0.0));
  EXPECT_NEAR(objective_value(m, x, 1, 1e-9), objective_value(m, x, 1, 0.0), 1e-9);
}
