#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "surface_fixtures.hpp"
#include "surfaces/smooth_surface.hpp"

using namespace ralign;
using namespace ralign::test;

namespace {

constexpr double kR = 0.3;

Vec3 direction(int k) {
  // Deterministic directions spread over the sphere (a spiral).
  const double z = 1 - (2 * k + 1) / 64.0, r = std::sqrt(1 - z * z), a = 2.39996 * k;
  return Vec3(r * std::cos(a), r * std::sin(a), z);
}

// The least distance from x over a dense lattice of the patches near it.
double brute_distance(const SmoothSurface& s, const Vec3& x, double bound) {
  double best = std::numeric_limits<double>::infinity();
  const int n = 40;
  for (int f = 0; f < s.num_faces(); ++f) {
    if (s.patch_box(f).squared_distance(x) > bound * bound) continue;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j)
        best = std::min(best, (s.point(f, double(i) / n, double(j) / n) - x).norm());
  }
  return best;
}

bool interior(const SurfaceHit& h) { return h.u > 1e-9 && h.v > 1e-9 && 1 - h.u - h.v > 1e-9; }

}  // namespace

TEST(SmoothSurfaceQueries, ClosestIsTheGlobalNearestAndOrthogonal) {
  const SmoothSurface s(spec_of("ball", icosphere(2, kR)));
  double worst_orthogonality = 0;
  for (int k = 0; k < 32; ++k) {
    const double r = kR * (1 + 0.25 * std::sin(1.7 * k));  // inside and outside
    const Vec3 x = r * direction(k);
    const SurfaceHit h = s.closest(x);
    ASSERT_GE(h.face, 0);
    EXPECT_NEAR(h.distance, (h.point - x).norm(), 1e-16);
    EXPECT_LT((s.point(h.face, h.u, h.v) - h.point).norm(), 1e-16);
    EXPECT_LE(h.distance, brute_distance(s, x, h.distance + 0.05) + 1e-15);
    // The same answer walking from a face on the far side.
    const SurfaceHit w = s.closest(x, s.closest(-x).face);
    EXPECT_NEAR(w.distance, h.distance, 1e-15);
    if (interior(h)) {
      const PatchDerivatives d = s.derivatives(h.face, h.u, h.v);
      const Vec3 off = (x - h.point) / h.distance;
      worst_orthogonality = std::max({worst_orthogonality, std::abs(off.dot(d.xu.normalized())),
                                      std::abs(off.dot(d.xv.normalized()))});
    }
  }
  std::printf("[ figures  ] closest point: largest |cos| between the offset and a tangent %.2e\n",
              worst_orthogonality);
  EXPECT_LT(worst_orthogonality, 1e-12);
}

TEST(SmoothSurfaceQueries, OffsetAlongTheNormalComesBackToItsPoint) {
  const SmoothSurface s(spec_of("ball", icosphere(2, kR)));
  double worst_point = 0, worst_distance = 0;
  for (int f = 0; f < s.num_faces(); f += 7) {
    for (const Vec2& uv : {Vec2(0.2, 0.3), Vec2(0.6, 0.1), Vec2(0.05, 0.9), Vec2(0.0, 0.5)}) {
      const Vec3 p = s.point(f, uv.x(), uv.y());
      const Vec3 n = s.normal(f, uv.x(), uv.y());
      for (double d : {1e-9, 1e-4, -1e-4, 0.02, -0.05}) {
        if (uv.x() == 0.0) continue;  // on a border the normals of two patches differ
        const SurfaceHit h = s.closest(p + d * n, f);
        worst_point = std::max(worst_point, (h.point - p).norm() / kR);
        worst_distance = std::max(worst_distance, std::abs(h.distance - std::abs(d)) / kR);
        EXPECT_EQ(s.signed_distance(p + d * n) < 0, d < 0) << f << " " << d;
      }
    }
  }
  std::printf(
      "[ figures  ] closest point of p + d n: point error %.2e, distance error %.2e "
      "(relative to the radius)\n",
      worst_point, worst_distance);
  EXPECT_LT(worst_point, 1e-12);
  EXPECT_LT(worst_distance, 1e-12);
}

TEST(SmoothSurfaceQueries, InsideOfASphereAndOfACubeNextToItsCreases) {
  const SmoothSurface ball(spec_of("ball", icosphere(2, kR)));
  const Mesh& m = ball.triangulation();
  EXPECT_TRUE(ball.inside(Vec3::Zero()));
  EXPECT_FALSE(ball.inside(Vec3(1, 1, 1)));
  for (int v = 0; v < m.num_nodes(); v += 5) {
    EXPECT_TRUE(ball.inside((1 - 1e-9) * m.nodes[v])) << v;
    EXPECT_FALSE(ball.inside((1 + 1e-9) * m.nodes[v])) << v;
    EXPECT_EQ(ball.signed_distance(m.nodes[v]), 0.0);
  }
  // Next to the cube's edges and corners, in every octant around them.
  const SmoothSurface box(spec_of("box", cube_surface(2)));
  for (const Vec3& c : {Vec3(1, 1, 1), Vec3(0, 0, 0), Vec3(1, 0, 0.5), Vec3(0.5, 1, 0)}) {
    for (int o = 0; o < 8; ++o) {
      for (double e : {1e-3, 1e-8}) {
        const Vec3 d(o & 1 ? e : -e, o & 2 ? e : -e, o & 4 ? 0.7 * e : -0.7 * e);
        const Vec3 x = c + d;
        const bool in = (x.array() > 0).all() && (x.array() < 1).all();
        EXPECT_EQ(box.inside(x), in) << x.transpose();
      }
    }
  }
}

TEST(SmoothSurfaceQueries, SegmentCrossesTheSurfaceOnIt) {
  const SmoothSurface s(spec_of("ball", icosphere(2, kR)));
  double worst = 0;
  for (int k = 0; k < 32; ++k) {
    const Vec3 p = 0.1 * direction(k), q = 0.5 * direction(k + 7);
    const auto c = s.intersect_segment(p, q);
    ASSERT_TRUE(c.has_value()) << k;
    EXPECT_GT(c->t, 0);
    EXPECT_LT(c->t, 1);
    EXPECT_LT((c->point - (p + c->t * (q - p))).norm(), 1e-16);
    worst = std::max(worst, c->hit.distance);
    // Reversed, the same place.
    const auto r = s.intersect_segment(q, p);
    ASSERT_TRUE(r.has_value());
    EXPECT_LT((r->point - c->point).norm(), 1e-12);
  }
  std::printf(
      "[ figures  ] segment crossing: largest distance of the crossing to the surface %.2e\n",
      worst);
  EXPECT_LT(worst, 1e-14);
  EXPECT_FALSE(s.intersect_segment(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0)).has_value());     // inside
  EXPECT_FALSE(s.intersect_segment(Vec3(-1, 0.01, 0), Vec3(1, 0, 0.02)).has_value());  // twice
}

TEST(SmoothSurfaceQueries, OpenSheetCrossingStopsAtItsBorder) {
  const SmoothSurface s(spec_of("sheet", height_sheet(6, 0.1)));
  const auto c = s.intersect_segment(Vec3(0.4, 0.5, -0.5), Vec3(0.45, 0.55, 0.5));
  ASSERT_TRUE(c.has_value());
  EXPECT_LT(c->hit.distance, 1e-14);
  // Past the border the side changes with no sheet there.
  EXPECT_FALSE(s.intersect_segment(Vec3(1.2, 0.5, -0.5), Vec3(1.2, 0.5, 0.5)).has_value());
}
