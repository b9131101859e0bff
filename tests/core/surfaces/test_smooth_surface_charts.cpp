#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "surface_fixtures.hpp"
#include "surfaces/surface_charts.hpp"

using namespace ralign;
using namespace ralign::test;

namespace {

// A star around the point p of a surface with unit normal n: a ring of six
// points in its tangent plane at distance h, an apex on each side.
TetLocalMesh tangent_star(const Vec3& p, const Vec3& n, double h) {
  const Vec3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  std::vector<Vec3> ring;
  for (int k = 0; k < 6; ++k)
    ring.push_back(p + h * (std::cos(k * M_PI / 3) * t1 + std::sin(k * M_PI / 3) * t2));
  TetLocalMesh m;
  for (int k = 0; k < 6; ++k)
    for (const Vec3& apex : {Vec3(p + h * n), Vec3(p - h * n)}) {
      const Vec3 &a = ring[k], &b = ring[(k + 1) % 6];
      if (sigma(p, a, b, apex) > 0)
        m.add(a, b, apex);
      else
        m.add(b, a, apex);
    }
  return m;
}

}  // namespace

TEST(SmoothSurfaceCharts, NodeMovedOnAPatchStaysOnTheSurface) {
  const SmoothSurface s(spec_of("ball", icosphere(2, 0.3)));
  const int face = 17;
  const Vec3 p = s.point(face, 0.4, 0.3), n = s.normal(face, 0.4, 0.3);
  const TetLocalMesh m = tangent_star(p, n, 0.02);
  MoveSettings settings;
  settings.max_iterations = 20;
  const TetSurfaceMoveResult r =
      minimize_on_surface(m, patch_chart(s, face), Vec2(0.45, 0.28), settings);
  EXPECT_LT(s.closest(r.x, face).distance, 1e-15);
  EXPECT_GE(std::min({r.uv.x(), r.uv.y(), 1 - r.uv.x() - r.uv.y()}), 0.0);
  // The star is symmetric about p's normal: the node comes back near p (the
  // patch curves away from the tangent plane, so not exactly).
  EXPECT_LT((r.x - p).norm(), 1e-3);
  EXPECT_LT(r.value, objective_value(m, s.point(face, 0.45, 0.28), 1, 0.0));
}

TEST(SmoothSurfaceCharts, NodeOnAFeatureCurveIsOnBothPatches) {
  const SmoothSurface s(spec_of("box", cube_surface(2)));
  const FeatureCurve& c = s.feature_curves()[0];
  const CubicSegment3& q = c.curve.segments[0];
  const Vec3 p = q.eval(0.5);
  const Vec3 tangent = q.d1(0.5).normalized();
  const TetLocalMesh m = tangent_star(p, tangent.unitOrthogonal(), 0.1);
  MoveSettings settings;
  settings.max_iterations = 20;
  const TetCurveMoveResult r = minimize_on_curve(m, segment_chart(c.curve, 0), 0.3, 0, 1, settings);
  EXPECT_GE(r.t, 0.0);
  EXPECT_LE(r.t, 1.0);
  // On the curve, hence on the border of both its patches: at distance 0 of the surface.
  EXPECT_LT(s.closest(r.x).distance, 1e-15);
  EXPECT_LT(std::abs(r.t - 0.5), 1e-6);
}
