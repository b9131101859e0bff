#include <gtest/gtest.h>

#include <cmath>

#include "metric/tet_quality.hpp"
#include "tet_fixtures.hpp"

using namespace ralign;

namespace {

// The definition itself: S = A W^-1 with W the unit regular tetrahedron's edges.
double mean_ratio_by_definition(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const TetMesh r = test::regular_tet();
  Eigen::Matrix3d A, W;
  A << b - a, c - a, d - a;
  W << r.nodes[1] - r.nodes[0], r.nodes[2] - r.nodes[0], r.nodes[3] - r.nodes[0];
  const Eigen::Matrix3d S = A * W.inverse();
  const double s = S.determinant();
  return (s < 0 ? -3.0 : 3.0) * std::cbrt(s * s) / S.squaredNorm();
}

}  // namespace

TEST(TetQuality, RegularTetIsOneAtAnyPlaceSizeAndTurn) {
  const TetMesh r = test::regular_tet();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 shift(-4, 5, 0.25);
  auto at = [&](int i, double scale) {
    Vec3 p = scale * (R * r.nodes[i]) + shift;
    return p;
  };
  for (double scale : {1e-4, 1.0, 3e3}) {
    EXPECT_NEAR(mean_ratio(at(0, scale), at(1, scale), at(2, scale), at(3, scale)), 1.0, 1e-12);
  }
  EXPECT_NEAR(tet_sigma(r.nodes[0], r.nodes[1], r.nodes[2], r.nodes[3]), 1.0, 1e-15);
  EXPECT_NEAR(tet_frobenius2(r.nodes[0], r.nodes[1], r.nodes[2], r.nodes[3]), 3.0, 1e-15);
}

TEST(TetQuality, MatchesTheDefinitionAndTheEdgeFormula) {
  const Vec3 o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  // The corner tetrahedron: V = 1/6, sum l^2 = 9: q = 12 (1/2)^(2/3) / 9.
  EXPECT_NEAR(mean_ratio(o, x, y, z), 12 * std::cbrt(0.25) / 9, 1e-15);
  EXPECT_NEAR(mean_ratio(o, x, z, y), -12 * std::cbrt(0.25) / 9, 1e-15);  // inverted
  const Vec3 p[4] = {Vec3(0.1, -0.3, 0.2), Vec3(1.3, 0.2, -0.1), Vec3(0.4, 1.1, 0.3),
                     Vec3(0.2, 0.5, 0.9)};
  for (int swap = 0; swap < 2; ++swap) {
    const Vec3& c = swap ? p[3] : p[2];
    const Vec3& d = swap ? p[2] : p[3];
    EXPECT_NEAR(mean_ratio(p[0], p[1], c, d), mean_ratio_by_definition(p[0], p[1], c, d), 1e-14);
  }
  // Nearly flat: near zero.
  EXPECT_LT(std::abs(mean_ratio(o, x, y, Vec3(0.3, 0.3, 1e-9))), 1e-5);
}

TEST(TetQuality, KuhnCubeTetsAllHaveTheSameQuality) {
  // Every tetrahedron of the split cube: V = 1/6, sum l^2 = 10 (scaled by 1/n).
  const std::vector<double> q = tet_qualities(test::cube_grid(2));
  ASSERT_EQ(q.size(), 48u);
  for (double v : q) EXPECT_NEAR(v, 12 * std::cbrt(0.25) / 10, 1e-14);
}
