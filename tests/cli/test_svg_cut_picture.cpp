// The cut-plane picture (core/cli/svg_cut_picture): sections on hand-built
// tetrahedra, colours by quality, a sphere's trace, the domain's outline.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <set>

#include "svg_cut_picture.hpp"

namespace ralign::cli {
namespace {

// n^3 cubes over [0, 1]^3, each in the six tetrahedra about its diagonal
// (Kuhn), positively oriented.
TetMesh kuhn_cube(int n) {
  TetMesh m;
  auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        m.nodes.emplace_back(double(i) / n, double(j) / n, double(k) / n);
  const int paths[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& path : paths) {
          int c[3] = {i, j, k};
          Tet t;
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[path[s]];
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          const Vec3 a = m.nodes[t[0]];
          if ((m.nodes[t[1]] - a).dot((m.nodes[t[2]] - a).cross(m.nodes[t[3]] - a)) < 0)
            std::swap(t[2], t[3]);
          m.tets.push_back(t);
        }
  return m;
}

// A latitude-longitude sphere: poles, `rings` rings of `segments` vertices.
Mesh uv_sphere(const Vec3& centre, double r, int rings, int segments) {
  Mesh s;
  s.nodes.push_back(centre + Vec3(0, 0, r));
  for (int i = 1; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double theta = M_PI * i / (rings + 1), phi = 2 * M_PI * j / segments;
      s.nodes.push_back(centre + r * Vec3(std::sin(theta) * std::cos(phi),
                                          std::sin(theta) * std::sin(phi), std::cos(theta)));
    }
  s.nodes.push_back(centre - Vec3(0, 0, r));
  const int south = static_cast<int>(s.nodes.size()) - 1;
  auto ring = [segments](int i, int j) { return 1 + (i - 1) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) {
    s.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
    s.triangles.push_back({south, ring(rings, j + 1), ring(rings, j)});
    for (int i = 1; i < rings; ++i) {
      s.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      s.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  }
  return s;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The fills of the section polygons, in order.
std::vector<std::string> section_fills(const std::string& svg) {
  std::vector<std::string> fills;
  const std::regex polygon("<polygon class=\"section\" points=\"[^\"]*\" fill=\"(#[0-9a-f]{6})\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), polygon);
       it != std::sregex_iterator(); ++it)
    fills.push_back((*it)[1]);
  return fills;
}

// Crossing: some corner strictly above, some strictly below (no corner on the plane).
int brute_force_cut(const TetMesh& m, const CutPlane& p) {
  int n = 0;
  for (const Tet& t : m.tets) {
    bool above = false, below = false;
    for (int v : t) {
      const double s = (m.nodes[v] - p.origin).dot(p.normal);
      above |= s > 0;
      below |= s < 0;
    }
    n += above && below;
  }
  return n;
}

TEST(CutPicture, OneSectionForEveryTetrahedronTheplaneCuts) {
  const TetMesh m = kuhn_cube(3);
  const std::vector<double> q(m.tets.size(), 0.7);
  const std::vector<CutSurface> none;
  for (const CutPlane& plane : {CutPlane{Vec3(0.5, 0.5, 0.3), Vec3::UnitZ()},
                                CutPlane{Vec3(0.41, 0.5, 0.5), Vec3(1, 0.3, -0.2)},
                                CutPlane{Vec3(0.5, 0.5, 0.5), Vec3(1, 1, 1)}}) {
    const int expected = brute_force_cut(m, plane);
    int sections = 0;
    for (int t = 0; t < m.num_tets(); ++t) {
      const std::vector<Vec3> s = tet_section(m, t, plane);
      if (s.empty()) continue;
      ++sections;
      EXPECT_TRUE(s.size() == 3 || s.size() == 4);
      for (const Vec3& c : s) EXPECT_NEAR((c - plane.origin).dot(plane.normal), 0, 1e-15);
    }
    EXPECT_GT(expected, 20);
    EXPECT_EQ(sections, expected);
    const std::string svg = cut_picture_svg({m, q, none, plane, "cube"});
    EXPECT_EQ(count(svg, "class=\"section\""), expected);
    EXPECT_NE(svg.find(": " + std::to_string(expected) + " tetrahedra"), std::string::npos);
  }
}

TEST(CutPicture, SectionsTileThePlaneInsideTheCube) {
  // The sections of the cut at z = 0.3 cover the unit square once: their areas sum to 1.
  const TetMesh m = kuhn_cube(3);
  const CutPlane plane{Vec3(0.5, 0.5, 0.3), Vec3::UnitZ()};
  double area = 0;
  for (int t = 0; t < m.num_tets(); ++t) {
    const std::vector<Vec3> s = tet_section(m, t, plane);
    for (size_t k = 1; k + 1 < s.size(); ++k)
      area += 0.5 * (s[k] - s[0]).cross(s[k + 1] - s[0]).norm();
  }
  EXPECT_NEAR(area, 1.0, 1e-12);
}

TEST(CutPicture, APlaneThroughFacesDrawsEachFaceOnce) {
  // z = 1/3 is a layer of nodes: the faces in it are drawn by the tetrahedra below only,
  // and the tetrahedra touching it at a corner or an edge draw nothing.
  const TetMesh m = kuhn_cube(3);
  const CutPlane plane{Vec3(0.5, 0.5, 1.0 / 3), Vec3::UnitZ()};
  int sections = 0;
  double area = 0;
  for (int t = 0; t < m.num_tets(); ++t) {
    const std::vector<Vec3> s = tet_section(m, t, plane);
    if (s.empty()) continue;
    ++sections;
    ASSERT_EQ(s.size(), 3u);
    area += 0.5 * (s[1] - s[0]).cross(s[2] - s[0]).norm();
  }
  EXPECT_EQ(sections, 18);  // 9 squares, 2 triangles each
  EXPECT_NEAR(area, 1.0, 1e-12);
}

TEST(CutPicture, ColoursFollowQuality) {
  // Darker (less light) for worse tetrahedra, the bar's ends, purple for inverted.
  auto light = [](const std::string& c) {
    return std::stoi(c.substr(1, 2), nullptr, 16) + std::stoi(c.substr(3, 2), nullptr, 16) +
           std::stoi(c.substr(5, 2), nullptr, 16);
  };
  int previous = -1;
  for (int k = 1; k <= 20; ++k) {
    const int l = light(tet_quality_colour(k / 20.0));
    EXPECT_GT(l, previous) << "q = " << k / 20.0;
    previous = l;
  }
  EXPECT_EQ(tet_quality_colour(1.0), "#ffffcc");
  EXPECT_EQ(tet_quality_colour(1e-9), "#800026");
  EXPECT_EQ(tet_quality_colour(0.0), "#400040");
  EXPECT_EQ(tet_quality_colour(-0.5), "#400040");

  // Each section carries its own tetrahedron's colour.
  const TetMesh m = kuhn_cube(2);
  std::vector<double> q(m.tets.size());
  for (size_t t = 0; t < q.size(); ++t) q[t] = (t % 7 == 3) ? -0.2 : 0.05 + 0.9 * t / q.size();
  const CutPlane plane{Vec3(0.5, 0.5, 0.3), Vec3::UnitZ()};
  const std::vector<CutSurface> none;
  std::vector<std::string> expected;
  for (int t = 0; t < m.num_tets(); ++t)
    if (!tet_section(m, t, plane).empty()) expected.push_back(tet_quality_colour(q[t]));
  const std::string svg = cut_picture_svg({m, q, none, plane, "colours"});
  EXPECT_EQ(section_fills(svg), expected);
  EXPECT_EQ(count(svg, "class=\"inverted\""),
            std::count(expected.begin(), expected.end(), tet_quality_colour(-1)));
}

TEST(CutPicture, TheTraceOfASphereIsAClosedCircle) {
  const Vec3 centre(0.5, 0.5, 0.5);
  const double r = 0.3, offset = 0.07;
  const Mesh sphere = uv_sphere(centre, r, 31, 64);
  const CutPlane plane{centre + Vec3(0, 0.6, 0.8) * offset, Vec3(0, 0.6, 0.8)};
  const auto trace = plane_trace(sphere, plane);
  ASSERT_GT(trace.size(), 40u);
  // Every end is shared by exactly two segments (same coordinates, bit for bit), and the
  // segments form one loop.
  std::map<std::array<double, 3>, std::vector<int>> ends;
  for (size_t s = 0; s < trace.size(); ++s)
    for (const Vec3& e : trace[s]) ends[{e.x(), e.y(), e.z()}].push_back(static_cast<int>(s));
  for (const auto& [point, segments] : ends) EXPECT_EQ(segments.size(), 2u);
  std::set<int> seen = {0};
  for (int s = 0, from = 0;;) {
    const Vec3& e = trace[s][1 - from];
    const std::vector<int>& at = ends[{e.x(), e.y(), e.z()}];
    const int next = at[0] == s ? at[1] : at[0];
    if (next == 0) break;
    ASSERT_TRUE(seen.insert(next).second);
    from = trace[next][0] == e ? 0 : 1;
    s = next;
  }
  EXPECT_EQ(seen.size(), trace.size());
  // On the circle of radius sqrt(r^2 - offset^2) about the plane's foot of the centre, to
  // the chords' sagitta.
  const double radius = std::sqrt(r * r - offset * offset);
  const Vec3 foot = plane.origin;
  for (const auto& segment : trace)
    for (const Vec3& e : segment) {
      EXPECT_NEAR((e - foot).dot(plane.normal.normalized()), 0, 1e-15);
      EXPECT_NEAR((e - foot).norm(), radius, 2e-3);
    }
  // And in the picture: one bold trace, named in the legend.
  const TetMesh m = kuhn_cube(2);
  const std::vector<double> q(m.tets.size(), 0.8);
  const std::vector<CutSurface> surfaces = {{"ball", sphere}};
  const std::string svg = cut_picture_svg({m, q, surfaces, plane, "sphere"});
  EXPECT_EQ(count(svg, "class=\"trace\""), 1);
  EXPECT_NE(svg.find("surface ball"), std::string::npos);
}

TEST(CutPicture, TheOutlineIsTheDomainsSection) {
  // z = 0.3 through the cube: the outline is the unit square, length 4, on its sides.
  const TetMesh m = kuhn_cube(3);
  const auto outline = boundary_trace(m, {Vec3(0.5, 0.5, 0.3), Vec3::UnitZ()});
  double length = 0;
  for (const auto& [a, b] : outline) {
    length += (b - a).norm();
    for (const Vec3& e : {a, b}) {
      EXPECT_DOUBLE_EQ(e.z(), 0.3);
      EXPECT_NEAR(std::min({e.x(), 1 - e.x(), e.y(), 1 - e.y()}), 0, 1e-15);
    }
  }
  EXPECT_NEAR(length, 4, 1e-12);
}

TEST(CutPicture, APlaneMissingTheMeshIsStillAPicture) {
  const TetMesh m = kuhn_cube(1);
  const std::vector<double> q(m.tets.size(), 1.0);
  const std::vector<CutSurface> none;
  const std::string svg = cut_picture_svg({m, q, none, {Vec3(0, 0, 2), Vec3::UnitZ()}, "missed"});
  EXPECT_EQ(count(svg, "class=\"section\""), 0);
  EXPECT_NE(svg.find(": 0 tetrahedra"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  const std::vector<double> wrong(3, 1.0);
  EXPECT_THROW(cut_picture_svg({m, wrong, none, {}, "wrong"}), std::invalid_argument);
}

TEST(CutPicture, TheTitleIsEscaped) {
  const TetMesh m = kuhn_cube(1);
  const std::vector<double> q(m.tets.size(), 1.0);
  const std::vector<CutSurface> none;
  const std::string svg = cut_picture_svg({m, q, none, {}, "a < b & c"});
  EXPECT_NE(svg.find("a &lt; b &amp; c"), std::string::npos);
}

}  // namespace
}  // namespace ralign::cli
