#include <gtest/gtest.h>

#include <cmath>

#include "geometry/surface.hpp"
#include "metric/objective.hpp"
#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/errors.hpp"

using namespace ralign;

namespace {

double min_over(const std::vector<double>& q) { return *std::min_element(q.begin(), q.end()); }

// The message of the CurveError that aligning `curve` throws; a test failure (and "") when
// it throws none.
std::string curve_error(Aligner& al, const CurveSpec& curve) {
  try {
    al.align({curve});
  } catch (const CurveError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no CurveError for '" << curve.id << "'";
  return "";
}

// 3-D mean ratio, negative when flipped against the reference normal.
std::vector<double> surface_qualities(const Mesh& current, const ReferenceSurface& ref) {
  std::vector<double> q;
  for (int f = 0; f < current.num_triangles(); ++f) {
    const Triangle& t = current.triangles[f];
    const Vec3 &a = current.nodes[t[0]], &b = current.nodes[t[1]], &c = current.nodes[t[2]];
    const double s = (b - a).cross(c - a).dot(ref.normal(f)) > 0 ? 1 : -1;
    q.push_back(s * mean_ratio(a, b, c));
  }
  return q;
}

// Distance of x to the piecewise-linear reference surface.
double off_surface(const ReferenceSurface& ref, const Vec3& x, int near_face) {
  return (ref.closest(x, near_face).x - x).norm();
}

}  // namespace

TEST(Surface, PlaneFrameOfZ0KeepsCoordinates) {
  const PlaneFrame f = frame_of(CurvePlane{});
  EXPECT_EQ(f.to_plane(Vec3(0.3, -2, 5)), Vec2(0.3, -2));
  const PlaneFrame g = PlaneFrame::at(Vec3(1, 2, 3), Vec3(1, 1, 0));
  const Vec3 x(0.4, 0.7, -1);
  const Vec2 q = g.to_plane(x);
  EXPECT_NEAR((g.to_space(q) - (x - (x - g.origin).dot(g.n) * g.n)).norm(), 0, 1e-14);
}

TEST(Surface, LiftInterpolatesTheTerrain) {
  const Mesh m = terrain_mesh(20);
  const Topology t = build_topology(m);
  const ReferenceSurface ref(m, t, frame_of(CurvePlane{}));
  SurfacePoint p;
  ASSERT_EQ(ref.lift(m.xy(45), p), 1);
  EXPECT_NEAR(p.x.z(), m.nodes[45].z(), 1e-14);
  ASSERT_EQ(ref.lift(Vec2(0.512, 0.377), p), 1);
  EXPECT_NEAR(p.x.z(), terrain_height(0.512, 0.377), 2e-3);  // piecewise linear
  EXPECT_EQ(ref.lift(Vec2(1.5, 0.5), p), 0);
}

TEST(Surface, LiftThroughAClosedSurfaceIsAmbiguous) {
  const Mesh m = sphere_mesh(2);
  const Topology t = build_topology(m);
  SurfacePoint p;
  const ReferenceSurface from_centre(m, t, frame_of(CurvePlane{}));
  EXPECT_EQ(from_centre.lift(Vec2(0.2, 0.1), p), 1);
  EXPECT_GT(p.x.z(), 0.0);
  const ReferenceSurface from_below(m, t, frame_of({Vec3(0, 0, -2), Vec3(0, 0, 1)}));
  EXPECT_EQ(from_below.lift(Vec2(0.2, 0.1), p), 2);
}

TEST(Surface, MetricMakesTheSurfaceTriangleTheIdeal) {
  // An equilateral triangle on the tilted plane z = x, seen in z = 0.
  const Vec3 p(0, 0, 0), a(1, 0, 1), n = Vec3(-1, 0, 1).normalized();
  const Vec3 u1 = a.normalized(), u2 = n.cross(u1);
  const Vec3 b = std::sqrt(2.0) * (0.5 * u1 + 0.5 * std::sqrt(3.0) * u2);
  ASSERT_NEAR(mean_ratio(p, a, b), 1.0, 1e-12);
  LocalMesh plain;
  plain.a = {a.head<2>()};
  plain.b = {b.head<2>()};
  EXPECT_LT(min_quality(plain, Vec2::Zero()), 0.95);  // the projection is not equilateral
  const double c = 1 / std::sqrt(2.0);                // the plane's tilt
  LocalMesh lifted = plain;
  Mat2 M;  // triangle plane (t1 = (c, 0, c), t2 = (0, 1, 0)) -> z = 0
  M << c, 0, 0, 1;
  lifted.add_metric(M.inverse());
  EXPECT_NEAR(min_quality(lifted, Vec2::Zero()), 1.0, 1e-12);
  // The derivatives still match finite differences with a metric.
  const Vec2 x(0.1, 0.05);
  const ObjectiveValue v = objective(lifted, x, 1, 0.0);
  const double h = 1e-6;
  for (int i = 0; i < 2; ++i) {
    Vec2 e = Vec2::Zero();
    e[i] = h;
    const double fd =
        (objective_value(lifted, x + e, 1, 0) - objective_value(lifted, x - e, 1, 0)) / (2 * h);
    EXPECT_NEAR(v.gradient[i], fd, 1e-6 * (1 + std::abs(fd)));
    const Vec2 gd =
        (objective(lifted, x + e, 1, 0).gradient - objective(lifted, x - e, 1, 0).gradient) /
        (2 * h);
    EXPECT_NEAR(v.hessian(0, i), gd[0], 1e-5 * (1 + std::abs(gd[0])));
    EXPECT_NEAR(v.hessian(1, i), gd[1], 1e-5 * (1 + std::abs(gd[1])));
  }
}

TEST(Surface, TerrainWithAClosedCurve) {
  const Mesh terrain = terrain_mesh();
  ASSERT_NEAR(terrain.num_triangles(), 7000, 100);
  Aligner al(terrain);
  const CurveSpec contour = terrain_curves()[0];
  const AlignReport r = al.align({contour});
  ASSERT_EQ(r.status, AlignStatus::Aligned) << r.message;
  EXPECT_DOUBLE_EQ(r.curves[0].coverage, 1.0);
  const Mesh m = al.current_mesh();
  const Topology topo = build_topology(terrain);
  const ReferenceSurface ref(terrain, topo, frame_of(CurvePlane{}));
  const auto q = surface_qualities(m, ref);
  EXPECT_GT(min_over(q), 0.0) << "a triangle is flipped";
  const auto q0 = surface_qualities(terrain, ref);
  EXPECT_GE(min_over(q), 0.6 * min_over(q0));
  EXPECT_GE(r.quality_after.mean, r.quality_before.mean);
  // Every node on the reference surface.
  for (int v = 0; v < m.num_nodes(); ++v) {
    SurfacePoint p;
    ASSERT_EQ(ref.lift(m.xy(v), p), 1);
    EXPECT_NEAR(p.x.z(), m.nodes[v].z(), 1e-9 * 0.017) << "node " << v;
  }
  // Curve nodes on the lifted curve: their plane point is on the spline.
  const Curve spline = build_curve(contour);
  for (int v : r.curves[0].nodes) {
    const Vec2 x = m.xy(v);
    double best = 1e9;
    for (const CubicSegment& s : spline.segments)
      best = std::min(best, (s.eval(s.closest_t(x)) - x).norm());
    EXPECT_LT(best, 1e-9) << "node " << v;
  }
}

TEST(Surface, TerrainWithSeveralCurvesCornersAndAnOpenOne) {
  Aligner al(terrain_mesh());
  const AlignReport r = al.align(terrain_curves());
  ASSERT_EQ(r.status, AlignStatus::Aligned) << r.message;
  for (const CurveReport& c : r.curves) {
    EXPECT_DOUBLE_EQ(c.coverage, 1.0) << c.id;
    EXPECT_EQ(c.pinned_met, c.pinned_total) << c.id;
  }
  EXPECT_EQ(r.quality_after.inverted, 0);
}

TEST(Surface, SphereCap) {
  const Mesh sphere = sphere_mesh(4);
  Aligner al(sphere);
  const AlignReport r = al.align({sphere_cap_curve()});
  ASSERT_EQ(r.status, AlignStatus::Aligned) << r.message;
  EXPECT_DOUBLE_EQ(r.curves[0].coverage, 1.0);
  EXPECT_EQ(r.quality_after.inverted, 0);
  const Mesh m = al.current_mesh();
  const Topology topo = build_topology(sphere);
  const ReferenceSurface ref(sphere, topo, frame_of(CurvePlane{}));
  EXPECT_GT(min_over(surface_qualities(m, ref)), 0.0);
  for (int v = 0; v < m.num_nodes(); ++v)
    EXPECT_LT(off_surface(ref, m.nodes[v], ref.face_of_node(v)), 1e-9 * 0.05) << "node " << v;
  for (int v : r.curves[0].nodes) EXPECT_GT(m.nodes[v].z(), 0.8);  // on the upper cap
}

TEST(Surface, RefusesCurvesThatLeaveOrFold) {
  Aligner terrain(terrain_mesh(20));
  CurveSpec out;
  out.id = "outside";
  out.points = {{0.5, 0.5}, {1.4, 0.5}};
  const std::string leaves = curve_error(terrain, out);
  EXPECT_NE(leaves.find("'outside'"), std::string::npos) << leaves;
  EXPECT_NE(leaves.find("leaves the surface"), std::string::npos) << leaves;
  Aligner sphere(sphere_mesh(2));
  CurveSpec folded = sphere_cap_curve();
  folded.id = "folded";
  folded.plane.origin = Vec3(0, 0, -2);
  const std::string folds = curve_error(sphere, folded);
  EXPECT_NE(folds.find("'folded'"), std::string::npos) << folds;
  EXPECT_NE(folds.find("folds"), std::string::npos) << folds;
}

TEST(Surface, WarmStartOnATerrain) {
  Aligner al(terrain_mesh(40));
  CurveSpec c = terrain_curves()[0];
  ASSERT_EQ(al.align({c}).status, AlignStatus::Aligned);
  for (int step = 0; step < 5; ++step) {
    for (Vec2& p : c.points) p.x() += 0.01;
    const AlignReport r = al.advance({c});
    EXPECT_EQ(r.status, AlignStatus::Aligned) << r.message;
    EXPECT_EQ(r.quality_after.inverted, 0);
  }
}
