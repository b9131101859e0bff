#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "metric/objective.hpp"
#include "metric/triangle_energy.hpp"
#include "ralign/quality.hpp"

using namespace ralign;

namespace {

Vec6 stack(const Vec2* p) {
  Vec6 x;
  x << p[0], p[1], p[2];
  return x;
}

void unstack(const Vec6& x, Vec2* p) {
  for (int v = 0; v < 3; ++v) p[v] = x.segment<2>(2 * v);
}

double energy_at(const TriangleTarget& t, const Vec6& x, int n, double delta) {
  Vec2 p[3];
  unstack(x, p);
  return triangle_energy(t, p, n, delta);
}

Vec6 gradient_at(const TriangleTarget& t, const Vec6& x, int n, double delta) {
  Vec2 p[3];
  unstack(x, p);
  Vec6 g;
  triangle_energy(t, p, n, g, delta);
  return g;
}

// The gradient against central differences; the Hessian positive
// semi-definite and, with the ideal target (for which the map from the
// vertices to S is a scaled isometry on the shape modes), the
// eigen-projection (negative eigenvalues set to 0) of the differenced one.
void check(const TriangleTarget& t, Vec2 p0, Vec2 p1, Vec2 p2, int n, bool ideal = true,
           double delta = 0.0) {
  const Vec2 p[3] = {p0, p1, p2};
  const Vec6 x = stack(p);
  Vec6 g, g2;
  Mat6 H;
  const double f = triangle_energy(t, p, n, g, H, delta);
  EXPECT_NEAR(f, triangle_energy(t, p, n, delta), 1e-12 * f);
  EXPECT_NEAR(f, triangle_energy(t, p, n, g2, delta), 1e-12 * f);
  EXPECT_LT((g - g2).norm(), 1e-12 * (1 + g.norm()));
  const double h = 1e-6;
  Mat6 fd;
  for (int i = 0; i < 6; ++i) {
    Vec6 e = Vec6::Zero();
    e[i] = h;
    EXPECT_NEAR(g[i], (energy_at(t, x + e, n, delta) - energy_at(t, x - e, n, delta)) / (2 * h),
                1e-6 * (1 + std::abs(g[i])))
        << "gradient " << i;
    fd.col(i) = (gradient_at(t, x + e, n, delta) - gradient_at(t, x - e, n, delta)) / (2 * h);
  }
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(0.5 * (fd + fd.transpose()));
  const Mat6 projected = eig.eigenvectors() * eig.eigenvalues().cwiseMax(0.0).asDiagonal() *
                         eig.eigenvectors().transpose();
  if (ideal) {
    EXPECT_LT((H - projected).norm(), 1e-5 * (1 + projected.norm()));
  }
  EXPECT_GE(Eigen::SelfAdjointEigenSolver<Mat6>(H).eigenvalues().minCoeff(), -1e-9 * H.norm());
}

}  // namespace

TEST(TriangleEnergy, IdealTargetIsTheInverseMeanRatio) {
  const Vec2 p[3] = {{0.1, 0.2}, {1.3, 0.1}, {0.4, 0.9}};
  EXPECT_NEAR(triangle_energy(ideal_target(), p, 1), 1.0 / mean_ratio(p[0], p[1], p[2]), 1e-12);
  // The same as the local objective's term of this triangle, seen from any vertex.
  LocalMesh local;
  local.a = {p[1]};
  local.b = {p[2]};
  EXPECT_NEAR(triangle_energy(ideal_target(), p, 2), objective_value(local, p[0], 2, 0.0), 1e-12);
  const Vec2 eq[3] = {{0, 0}, {2, 0}, {1, std::sqrt(3.0)}};
  EXPECT_NEAR(triangle_energy(ideal_target(), eq, 1), 1.0, 1e-14);
}

TEST(TriangleEnergy, ReferenceTargetIsOneAtTheReferenceShapeAtAnySizeOrRotation) {
  const Vec2 r[3] = {{0, 0}, {4, 0}, {0.5, 0.3}};  // a thin triangle
  const TriangleTarget t = reference_target(r[0], r[1], r[2]);
  const Mat2 rot = Eigen::Rotation2Dd(0.7).toRotationMatrix();
  const Vec2 p[3] = {Vec2(1, 1) + 0.2 * rot * r[0], Vec2(1, 1) + 0.2 * rot * r[1],
                     Vec2(1, 1) + 0.2 * rot * r[2]};
  EXPECT_NEAR(triangle_energy(t, p, 1), 1.0, 1e-12);
  const Vec2 eq[3] = {{0, 0}, {1, 0}, {0.5, std::sqrt(0.75)}};
  EXPECT_GT(triangle_energy(t, eq, 1), 2.0);  // the equilateral is far from this target
}

TEST(TriangleEnergy, InvertedOrFlatIsInfinite) {
  const Vec2 flat[3] = {{0, 0}, {1, 0}, {2, 0}};
  const Vec2 inverted[3] = {{0, 0}, {0, 1}, {1, 0}};
  EXPECT_TRUE(std::isinf(triangle_energy(ideal_target(), flat, 1)));
  Vec6 g;
  EXPECT_TRUE(std::isinf(triangle_energy(ideal_target(), inverted, 1, g)));
  EXPECT_EQ(g.norm(), 0.0);
}

TEST(TriangleEnergy, GradientAndProjectedHessian) {
  for (int n : {1, 2}) {
    check(ideal_target(), {0.1, 0.2}, {1.3, 0.1}, {0.4, 0.9}, n);
    check(ideal_target(), {0, 0}, {3, 0.05}, {1.5, 0.2}, n);  // thin: strong negative curvature
    check(ideal_target(), {0, 0}, {1, 0}, {0.5, std::sqrt(0.75)}, n);  // w = 0
    check(reference_target({0, 0}, {2, 0}, {0, 1}), {0.2, 0.1}, {1.9, 0.3}, {0.1, 1.2}, n, false);
  }
}

TEST(TriangleEnergy, UntanglingDeltaIsFiniteEverywhereAndExactAtZero) {
  const Vec2 good[3] = {{0.1, 0.2}, {1.3, 0.1}, {0.4, 0.9}};
  EXPECT_EQ(triangle_energy(ideal_target(), good, 1, 0.0),
            triangle_energy(ideal_target(), good, 1));
  const Vec2 inverted[3] = {{0, 0}, {0, 1}, {1, 0.2}};
  EXPECT_TRUE(std::isfinite(triangle_energy(ideal_target(), inverted, 1, 0.05)));
  for (int n : {1, 2}) {
    check(ideal_target(), {0.1, 0.2}, {1.3, 0.1}, {0.4, 0.9}, n, true, 0.05);
    check(ideal_target(), {0, 0}, {0, 1}, {1, 0.2}, n, true, 0.05);  // inverted
    check(ideal_target(), {0, 0}, {3, 0.05}, {1.5, 0.2}, n, true, 0.05);
  }
}
