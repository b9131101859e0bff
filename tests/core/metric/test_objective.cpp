#include <gtest/gtest.h>

#include <cmath>

#include "metric/objective.hpp"

using namespace ralign;

namespace {

// A hexagonal star around the origin, slightly irregular.
LocalMesh star(double jitter) {
  LocalMesh m;
  std::vector<Vec2> ring;
  for (int k = 0; k < 6; ++k) {
    const double a = k * M_PI / 3 + jitter * std::sin(3.0 * k);
    ring.emplace_back((1 + 0.2 * jitter * k) * std::cos(a), (1 + 0.1 * jitter) * std::sin(a));
  }
  for (int k = 0; k < 6; ++k) {
    m.a.push_back(ring[k]);
    m.b.push_back(ring[(k + 1) % 6]);
  }
  return m;
}

void check_derivatives(const LocalMesh& m, const Vec2& x, int n, double delta) {
  const ObjectiveValue v = objective(m, x, n, delta);
  EXPECT_NEAR(v.value, objective_value(m, x, n, delta), 1e-12 * std::abs(v.value));
  const double h = 1e-6;
  for (int i = 0; i < 2; ++i) {
    Vec2 e = Vec2::Zero();
    e[i] = h;
    const double fd =
        (objective_value(m, x + e, n, delta) - objective_value(m, x - e, n, delta)) / (2 * h);
    EXPECT_NEAR(v.gradient[i], fd, 1e-6 * (1 + std::abs(fd))) << "gradient " << i;
    const Vec2 gd =
        (objective(m, x + e, n, delta).gradient - objective(m, x - e, n, delta).gradient) / (2 * h);
    for (int j = 0; j < 2; ++j)
      EXPECT_NEAR(v.hessian(j, i), gd[j], 1e-5 * (1 + std::abs(gd[j]))) << "hessian " << j << i;
  }
}

}  // namespace

TEST(Objective, SigmaOfEquilateralEqualsItsScale) {
  LocalMesh m;
  m.a = {Vec2(1, 0)};
  m.b = {Vec2(0.5, std::sqrt(3.0) / 2)};
  EXPECT_NEAR(sigma(Vec2(0, 0), m.a[0], m.b[0]), 1.0, 1e-14);
  EXPECT_NEAR(sigma_scale(m, Vec2(0, 0)), 1.0, 1e-14);
  EXPECT_NEAR(min_quality(m, Vec2(0, 0)), 1.0, 1e-14);
  // eq. (1): |S|^2 / (2 sigma) = 1 for the ideal triangle.
  EXPECT_NEAR(objective_value(m, Vec2(0, 0), 1, 0.0), 1.0, 1e-14);
}

TEST(Objective, HSigmaMatchesEq2) {
  EXPECT_DOUBLE_EQ(h_sigma(0.3, 0.0), 0.3);
  EXPECT_NEAR(h_sigma(0.0, 0.1), 0.1, 1e-15);  // delta = h(0)
  EXPECT_GT(h_sigma(-1.0, 0.1), 0.0);          // positive everywhere
  EXPECT_LT(h_sigma(-1.0, 0.1), h_sigma(-0.5, 0.1));
}

TEST(Objective, ChooseDeltaFollowsTheRule) {
  EXPECT_EQ(choose_delta(0.5, 1.0), 0.0);
  const double eps = 1e-3;
  EXPECT_NEAR(choose_delta(-0.2, 1.0), std::sqrt(eps * (eps + 0.2)), 1e-15);
}

TEST(Objective, BarrierWithoutDelta) {
  const LocalMesh m = star(0.0);
  EXPECT_TRUE(std::isinf(objective_value(m, Vec2(5, 0), 1, 0.0)));
  EXPECT_TRUE(std::isfinite(objective_value(m, Vec2(5, 0), 1, 0.1)));
}

TEST(Objective, GradientAndHessianMatchFiniteDifferences) {
  for (double jitter : {0.0, 0.15}) {
    const LocalMesh m = star(jitter);
    for (int n : {1, 2}) {
      check_derivatives(m, Vec2(0.1, -0.05), n, 0.0);
      check_derivatives(m, Vec2(0.1, -0.05), n, 0.05);
      check_derivatives(m, Vec2(1.4, 0.3), n, 0.2);  // outside the feasible region, modified
    }
  }
}

TEST(Objective, RegularStarIsStationaryAtItsCentre) {
  const ObjectiveValue v = objective(star(0.0), Vec2(0, 0), 1, 0.0);
  EXPECT_LT(v.gradient.norm(), 1e-12);
  EXPECT_GT(v.hessian.determinant(), 0.0);
}
