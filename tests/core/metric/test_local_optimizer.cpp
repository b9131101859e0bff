#include <gtest/gtest.h>

#include <cmath>

#include "metric/local_optimizer.hpp"

using namespace ralign;

namespace {

LocalMesh hexagon() {
  LocalMesh m;
  for (int k = 0; k < 6; ++k) {
    m.a.emplace_back(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3));
    m.b.emplace_back(std::cos((k + 1) * M_PI / 3), std::sin((k + 1) * M_PI / 3));
  }
  return m;
}

}  // namespace

TEST(LocalOptimizer, MovesToTheCentreOfARegularHexagon) {
  const MoveResult r = minimize_free(hexagon(), Vec2(0.3, -0.2), {});
  EXPECT_LT(r.x.norm(), 1e-5);
  EXPECT_NEAR(min_quality(hexagon(), r.x), 1.0, 1e-6);
}

TEST(LocalOptimizer, UntanglesANodeOutsideItsStar) {
  const LocalMesh m = hexagon();
  ASSERT_LT(min_sigma(m, Vec2(1.8, 0.4)), 0.0);
  MoveSettings s;
  s.max_iterations = 50;
  const MoveResult r = minimize_free(m, Vec2(1.8, 0.4), s);
  EXPECT_TRUE(r.untangled);
  EXPECT_GT(min_sigma(m, r.x), 0.0);
}

TEST(LocalOptimizer, NeverInvertsAValidLocalMesh) {
  // A non-convex star: the feasible region (kernel) is small.
  LocalMesh m;
  const std::vector<Vec2> ring{{1, 0}, {0.2, 0.2}, {0, 1}, {-1, 0}, {0, -1}, {0.2, -0.2}};
  for (size_t k = 0; k < ring.size(); ++k) {
    m.a.push_back(ring[k]);
    m.b.push_back(ring[(k + 1) % ring.size()]);
  }
  const Vec2 x0(0.0, 0.0);
  ASSERT_GT(min_sigma(m, x0), 0.0);
  for (int n : {1, 2}) {
    MoveSettings s;
    s.n = n;
    const MoveResult r = minimize_free(m, x0, s);
    EXPECT_GT(min_sigma(m, r.x), 0.0);
    EXPECT_LE(r.value, objective_value(m, x0, n, 0.0));
  }
}

TEST(LocalOptimizer, SlidesAlongALine) {
  const LocalMesh m = hexagon();
  const MoveResult r = minimize_on_line(m, Vec2(0.3, 0.0), Vec2(1, 0), -0.9, 0.9, {});
  EXPECT_NEAR(r.x.x(), 0.0, 1e-5);
  EXPECT_DOUBLE_EQ(r.x.y(), 0.0);
}
