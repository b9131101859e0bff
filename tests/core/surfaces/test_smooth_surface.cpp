#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ralign/errors.hpp"
#include "surface_fixtures.hpp"
#include "surfaces/smooth_surface.hpp"

using namespace ralign;
using namespace ralign::test;

namespace {

constexpr double kR = 0.3;

// Largest distance to the true sphere over a dense lattice of each patch,
// and the same for the flat triangles.
struct SphereError {
  double pn = 0, flat = 0;
};

SphereError sphere_error(const SmoothSurface& s) {
  SphereError e;
  const int n = 12;
  for (int f = 0; f < s.num_faces(); ++f) {
    const Triangle& t = s.triangulation().triangles[f];
    const Vec3 &a = s.triangulation().nodes[t[0]], &b = s.triangulation().nodes[t[1]],
               &c = s.triangulation().nodes[t[2]];
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const double u = double(i) / n, v = double(j) / n;
        e.pn = std::max(e.pn, std::abs(s.point(f, u, v).norm() - kR));
        e.flat = std::max(e.flat, std::abs((u * a + v * b + (1 - u - v) * c).norm() - kR));
      }
  }
  return e;
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// Largest angle between the normals of two patches along their shared
// smooth borders, and the largest gap between their border points.
struct BorderJump {
  double normal = 0, gap = 0;
};

BorderJump border_jump(const SmoothSurface& s) {
  BorderJump j;
  for (int f = 0; f < s.num_faces(); ++f) {
    const Triangle& t = s.triangulation().triangles[f];
    for (int k = 0; k < 3; ++k) {
      const int g = s.neighbour(f, k);
      if (g < f || s.is_feature(f, k)) continue;
      const Triangle& r = s.triangulation().triangles[g];
      for (int q = 1; q < 10; ++q) {
        const double tt = q / 10.0;
        Vec3 bf = Vec3::Zero(), bg = Vec3::Zero();
        bf[(k + 1) % 3] = 1 - tt;
        bf[(k + 2) % 3] = tt;
        for (int i = 0; i < 3; ++i) {
          if (r[i] == t[(k + 1) % 3]) bg[i] = 1 - tt;
          if (r[i] == t[(k + 2) % 3]) bg[i] = tt;
        }
        j.gap = std::max(j.gap, (s.point(f, bf[0], bf[1]) - s.point(g, bg[0], bg[1])).norm());
        j.normal =
            std::max(j.normal, angle_between(s.normal(f, bf[0], bf[1]), s.normal(g, bg[0], bg[1])));
      }
    }
  }
  return j;
}

// The constant coordinate of a cube side a face lies on (-1 if none).
int constant_axis(const Mesh& m, const Triangle& t) {
  for (int a = 0; a < 3; ++a)
    if (m.nodes[t[0]][a] == m.nodes[t[1]][a] && m.nodes[t[0]][a] == m.nodes[t[2]][a]) return a;
  return -1;
}

void expect_refused(const SurfaceSpec& spec, const std::string& text) {
  try {
    SmoothSurface s(spec);
    ADD_FAILURE() << "accepted; wanted: " << text;
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("surface '" + spec.id + "': ", 0), 0u) << e.what();
  }
}

}  // namespace

TEST(SmoothSurface, PassesThroughTheVerticesAndIsWatertight) {
  const SmoothSurface s(spec_of("ball", icosphere(2, kR)));
  const Mesh& m = s.triangulation();
  for (int f = 0; f < s.num_faces(); ++f) {
    EXPECT_EQ(s.point(f, 1, 0), m.nodes[m.triangles[f][0]]);
    EXPECT_EQ(s.point(f, 0, 1), m.nodes[m.triangles[f][1]]);
    EXPECT_EQ(s.point(f, 0, 0), m.nodes[m.triangles[f][2]]);
    for (int k = 0; k < 3; ++k) EXPECT_GE(s.neighbour(f, k), 0);
  }
  EXPECT_TRUE(s.closed());
  EXPECT_TRUE(s.feature_curves().empty());
  EXPECT_TRUE(s.corners().empty());
  EXPECT_LT(border_jump(s).gap, 1e-15 * kR);
}

TEST(SmoothSurface, IsFarCloserToTheSphereThanItsTriangulation) {
  double previous_pn = 0, previous_jump = 0;
  for (int level : {2, 3}) {
    const Mesh m = icosphere(level, kR);
    const SmoothSurface s(spec_of("ball", m));
    const SphereError e = sphere_error(s);
    const BorderJump j = border_jump(s);
    std::printf(
        "[ figures  ] icosphere level %d, %d triangles, mean edge %.4f: distance to the "
        "sphere PN %.3e, flat %.3e (ratio %.0f); normal jump across borders %.3f deg\n",
        level, m.num_triangles(), mean_edge(m), e.pn, e.flat, e.flat / e.pn, j.normal * 180 / M_PI);
    EXPECT_LT(e.pn, e.flat / 10);
    EXPECT_LT(j.normal * 180 / M_PI, 2.0);
    if (level == 3) {
      EXPECT_LT(e.pn, previous_pn / 8);
      EXPECT_LT(j.normal, previous_jump / 2);
    }
    previous_pn = e.pn, previous_jump = j.normal;
  }
}

TEST(SmoothSurface, NormalsAgreeAtEverySmoothVertex) {
  // G1 at vertices: every patch around a vertex has the vertex normal there.
  const SmoothSurface s(spec_of("ball", icosphere(1, kR)));
  const Mesh& m = s.triangulation();
  for (int f = 0; f < s.num_faces(); ++f) {
    for (int i = 0; i < 3; ++i) {
      const Vec3 b = Vec3::Unit(i);
      const Vec3 n = s.normal(f, b[0], b[1]);
      EXPECT_LT(angle_between(n, m.nodes[m.triangles[f][i]].normalized()), 0.05);
      // The outward orientation.
      EXPECT_GT(n.dot(m.nodes[m.triangles[f][i]]), 0);
    }
  }
}

TEST(SmoothSurface, CubeHasTwelveFeatureCurvesEightCornersAndFlatSides) {
  const SmoothSurface s(spec_of("box", cube_surface(3)));
  EXPECT_EQ(s.feature_curves().size(), 12u);
  ASSERT_EQ(s.corners().size(), 8u);
  for (int c : s.corners()) {
    const Vec3& p = s.triangulation().nodes[c];
    EXPECT_EQ((p.array() == 0.0 || p.array() == 1.0).count(), 3) << p.transpose();
  }
  EXPECT_EQ(s.pinned(), s.corners());
  for (const FeatureCurve& c : s.feature_curves()) {
    EXPECT_FALSE(c.closed);
    EXPECT_EQ(c.vertices.size(), 4u);  // corner, two inner nodes, corner
    EXPECT_NEAR(c.curve.length(), 1.0, 1e-14);
  }
  const Mesh& m = s.triangulation();
  for (int f = 0; f < s.num_faces(); ++f) {
    const int axis = constant_axis(m, m.triangles[f]);
    ASSERT_GE(axis, 0);
    const double value = m.nodes[m.triangles[f][0]][axis];
    Vec3 outward = Vec3::Zero();
    outward[axis] = value == 0 ? -1 : 1;
    for (double u : {0.0, 0.2, 0.5, 0.9})
      for (double v : {0.0, 0.1, 0.4})
        if (u + v <= 1) {
          EXPECT_LT(std::abs(s.point(f, u, v)[axis] - value), 1e-15);
          EXPECT_LT((s.normal(f, u, v) - outward).norm(), 1e-14);
        }
  }
}

TEST(SmoothSurface, FeatureBordersAreTheirCurvesSegments) {
  SurfaceSpec spec = spec_of("box", cube_surface(2));
  const SmoothSurface s(spec);
  const Mesh& m = s.triangulation();
  int checked = 0;
  for (int f = 0; f < s.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (!s.is_feature(f, k)) continue;
      const int a = m.triangles[f][(k + 1) % 3], b = m.triangles[f][(k + 2) % 3];
      for (const FeatureCurve& c : s.feature_curves()) {
        for (int seg = 0; seg < c.curve.num_segments(); ++seg) {
          const int p = c.vertices[seg], q = c.vertices[(seg + 1) % c.vertices.size()];
          if (!((p == a && q == b) || (p == b && q == a))) continue;
          for (double t : {0.1, 0.5, 0.8}) {
            const double tf = p == a ? t : 1 - t;  // along the face edge
            Vec3 bary = Vec3::Zero();
            bary[(k + 1) % 3] = 1 - tf;
            bary[(k + 2) % 3] = tf;
            EXPECT_LT((s.point(f, bary[0], bary[1]) - c.curve.eval(seg, t)).norm(), 1e-15);
          }
          ++checked;
        }
      }
    }
  }
  EXPECT_EQ(checked, 12 * 2 * 2);  // 12 edges, 2 segments each, seen from 2 faces
}

TEST(SmoothSurface, CurvedCreaseIsSharedByBothSides) {
  // Two spherical caps meeting at the unit circle at 90 degrees: the crease
  // is one closed feature curve without corners, both sides follow it, and
  // away from it the surface is smooth.
  const SmoothSurface s(spec_of("lens", lens_surface(4, 24, std::sqrt(2.0))));
  ASSERT_EQ(s.feature_curves().size(), 1u);
  const FeatureCurve& equator = s.feature_curves()[0];
  EXPECT_TRUE(equator.closed);
  EXPECT_EQ(equator.vertices.size(), 24u);
  EXPECT_TRUE(s.corners().empty());
  for (int i = 0; i < 24; ++i)
    for (double t : {0.25, 0.5}) EXPECT_NEAR(equator.curve.eval(i, t).norm(), 1.0, 1e-4);
  const BorderJump j = border_jump(s);
  EXPECT_LT(j.gap, 1e-15);
  EXPECT_LT(j.normal * 180 / M_PI, 2.0);
  // Across the crease the two sides' normals differ by the crease angle.
  double least = M_PI;
  for (int f = 0; f < s.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      if (!s.is_feature(f, k)) continue;
      const int g = s.neighbour(f, k);
      const Triangle& t = s.triangulation().triangles[f];
      const Triangle& r = s.triangulation().triangles[g];
      Vec3 bf = Vec3::Zero(), bg = Vec3::Zero();
      bf[(k + 1) % 3] = bf[(k + 2) % 3] = 0.5;
      for (int i = 0; i < 3; ++i)
        if (r[i] == t[(k + 1) % 3] || r[i] == t[(k + 2) % 3]) bg[i] = 0.5;
      EXPECT_LT((s.point(f, bf[0], bf[1]) - s.point(g, bg[0], bg[1])).norm(), 1e-15);
      least = std::min(least, angle_between(s.normal(f, bf[0], bf[1]), s.normal(g, bg[0], bg[1])));
    }
  EXPECT_NEAR(least * 180 / M_PI, 90, 5);  // 90 for the true caps, their coarse facets steeper
}

TEST(SmoothSurface, OpenSheetBorderIsOneLoopWithFourCorners) {
  const SmoothSurface s(spec_of("sheet", height_sheet(4, 0.1)));
  EXPECT_FALSE(s.closed());
  ASSERT_EQ(s.feature_curves().size(), 1u);
  EXPECT_TRUE(s.feature_curves()[0].closed);
  EXPECT_EQ(s.feature_curves()[0].vertices.size(), 16u);
  EXPECT_EQ(s.corners(), (std::vector<int>{0, 4, 20, 24}));
  EXPECT_THROW(s.inside(Vec3(0.5, 0.5, 0)), std::logic_error);
}

TEST(SmoothSurface, ExplicitFeatureEdgesAndPrescribedVertices) {
  SurfaceSpec spec = spec_of("sheet", height_sheet(4, 0.0));
  // A feature line across the sheet from border to border at y = 0.5.
  for (int i = 0; i < 4; ++i) spec.feature_edges.push_back({10 + i, 11 + i});
  spec.prescribed = {12, 12, 6};
  const SmoothSurface s(spec);
  // The line's ends meet the border loop: three feature edges there.
  EXPECT_EQ(s.corners(), (std::vector<int>{0, 4, 10, 14, 20, 24}));
  EXPECT_EQ(s.prescribed(), (std::vector<int>{6, 12}));
  EXPECT_EQ(s.pinned(), (std::vector<int>{0, 4, 6, 10, 12, 14, 20, 24}));
  // Chains end where three feature edges meet: the line and the border's
  // two halves, each of those with its sheet corners as spline corners.
  ASSERT_EQ(s.feature_curves().size(), 3u);
  int with_corners = 0;
  for (const FeatureCurve& c : s.feature_curves()) {
    EXPECT_FALSE(c.closed);
    with_corners += c.curve.corners.size() == 2;
  }
  EXPECT_EQ(with_corners, 2);
}

TEST(SmoothSurface, RefusesBadTriangulationsNamingThePlace) {
  Mesh fin = height_sheet(1, 0.0);  // two triangles (0,1,3), (0,3,2)
  fin.nodes.push_back(Vec3(0.5, 0.5, 1));
  fin.triangles.push_back({0, 3, 4});
  expect_refused(spec_of("fin", fin), "shared by more than two triangles");

  Mesh bowtie;
  bowtie.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0)};
  bowtie.triangles = {{0, 1, 2}, {0, 3, 4}};
  expect_refused(spec_of("bowtie", bowtie), "vertex 0 is non-manifold");

  Mesh flat = height_sheet(2, 0.0);
  flat.nodes[4] = 0.5 * (flat.nodes[0] + flat.nodes[8]);  // the centre on a diagonal
  flat.nodes[4] = flat.nodes[0];
  expect_refused(spec_of("flat", flat), "degenerate");

  // A Moebius strip: a band of squares whose ends are glued with a twist.
  Mesh strip;
  const int n = 6;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    for (int side : {-1, 1}) {
      const double w = 0.3 * side;
      strip.nodes.emplace_back((1 + w * std::cos(a / 2)) * std::cos(a),
                               (1 + w * std::cos(a / 2)) * std::sin(a), w * std::sin(a / 2));
    }
  }
  for (int i = 0; i < n; ++i) {
    const int a0 = 2 * i, a1 = 2 * i + 1;
    int b0 = 2 * ((i + 1) % n), b1 = b0 + 1;
    if (i == n - 1) std::swap(b0, b1);  // the twist
    strip.triangles.push_back({a0, b0, b1});
    strip.triangles.push_back({a0, b1, a1});
  }
  expect_refused(spec_of("moebius", strip), "not orientable");

  SurfaceSpec bad_edge = spec_of("sheet", height_sheet(2, 0.0));
  bad_edge.feature_edges = {{0, 8}};
  expect_refused(bad_edge, "feature edge (0, 8) is not an edge");
  SurfaceSpec bad_point = spec_of("sheet", height_sheet(2, 0.0));
  bad_point.prescribed = {9};
  expect_refused(bad_point, "prescribed vertex 9");
}
