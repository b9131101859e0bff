// The field's reference FSI benchmark, Turek & Hron (2006), on the
// project's own Gmsh mesh (examples/meshes/turek_hron.msh: 15,856 triangles,
// finer around the cylinder and the flag, minimum quality 0.748): the
// flag's outline ends on the cylinder, a hole in the mesh. Static, and
// bending like the benchmark's FSI2 mode step after step; and the junction
// cases (T, X, Y) on an unstructured mesh of the unit square.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "e2e_support.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/io/mesh_io.hpp"
#include "step/aligner_impl.hpp"

namespace ralign::e2e {
namespace {

Mesh read(const std::string& name) {
  return io::read_mesh(std::string(RALIGN_SOURCE_DIR) + "/examples/meshes/" + name).mesh;
}

// Both ends of the flag's outline are boundary nodes on the cylinder.
void expect_rooted(const Aligner& al, const AlignReport& r, const std::string& name) {
  ASSERT_EQ(r.curves.size(), 1u);
  for (int v : {r.curves[0].nodes.front(), r.curves[0].nodes.back()}) {
    EXPECT_TRUE(al.impl().ref.topo.is_boundary_node[v]) << name << ": node " << v;
    const Vec2 x = al.current_mesh().xy(v);
    EXPECT_NEAR((x - Vec2(0.2, 0.2)).norm(), 0.05, 1e-4) << name << ": off the cylinder";
  }
}

}  // namespace

TEST(TurekHron, TheFlagAtRestIsAlignedWithItsRootOnTheCylinder) {
  const Mesh mesh = read("turek_hron.msh");
  Aligner al(mesh);
  const AlignReport r = al.align({turek_hron_flag(0.0)});
  const Figures f = expect_aligned("Turek-Hron at rest", mesh, al, r);
  EXPECT_GE(f.min_quality, 0.3);
  EXPECT_TRUE(r.warnings.empty()) << r.message;
  expect_rooted(al, r, "at rest");
  // The root points lie on the true circle, just outside its polygon: both
  // snapped onto it, by less than a hundredth of an element.
  ASSERT_EQ(r.snaps.size(), 2u);
  for (const CurveSnap& s : r.snaps) {
    EXPECT_EQ(s.onto, "boundary");
    EXPECT_LT(s.distance, 1e-4);
  }
}

// The FSI2-like swing: tip deflection 0.08 sin(2 pi k / 40), two periods,
// every step warm-started from the last. Every step aligned, nothing
// inverted, no triangle below 0.3, boundary nodes on the reference boundary
// (expect_aligned checks each step).
TEST(TurekHron, TheBendingFlagIsAlignedEveryStep) {
  const Mesh mesh = read("turek_hron.msh");
  Aligner al(mesh);
  ASSERT_EQ(al.align({turek_hron_flag(0.0)}).status, AlignStatus::Aligned);
  double worst = 1;
  for (int k = 1; k <= 80; ++k) {
    const AlignReport r = al.advance({turek_hron_flag(turek_hron_deflection(k))});
    const Figures f = expect_aligned("Turek-Hron step " + std::to_string(k), mesh, al, r);
    worst = std::min(worst, f.min_quality);
    expect_rooted(al, r, "step " + std::to_string(k));
  }
  EXPECT_GE(worst, 0.3);
}

// Beyond the benchmark's amplitude: a deflection of 0.12, in one jump from
// rest and back.
TEST(TurekHron, LargeDeflectionsStayAligned) {
  const Mesh mesh = read("turek_hron.msh");
  Aligner al(mesh);
  for (double d : {0.12, -0.12, 0.0}) {
    const AlignReport r = al.advance({turek_hron_flag(d)});
    const Figures f = expect_aligned("Turek-Hron d = " + std::to_string(d), mesh, al, r);
    EXPECT_GE(f.min_quality, 0.3);
  }
}

namespace {

bool lists(const CurveReport& c, int v) {
  return std::find(c.nodes.begin(), c.nodes.end(), v) != c.nodes.end();
}

}  // namespace

// T, X and Y on an unstructured mesh: aligned, every curve covered through
// its junction nodes, q_min >= 0.3.
TEST(Junctions, TXAndYOnAnUnstructuredMesh) {
  const Mesh mesh = read("square.msh");
  const CurveSpec ring = circle("ring", {0.5, 0.5}, 0.25, 24);
  struct Case {
    std::string name;
    std::vector<CurveSpec> curves;
    int junctions;  // nodes on two curves or more
  };
  std::vector<Case> cases;
  cases.push_back({"T", {ring, open_curve("stem", {{0.5, 0.05}, {0.47, 0.15}, {0.5, 0.25}})}, 1});
  cases.push_back({"X", {ring, open_curve("line", {{0.1, 0.42}, {0.5, 0.47}, {0.9, 0.55}})}, 2});
  std::vector<CurveSpec> arms;
  for (int k = 0; k < 3; ++k) {
    const double a = 0.4 + 2 * M_PI * k / 3;
    const Vec2 o(0.52, 0.47), u(std::cos(a), std::sin(a)), w(-u.y(), u.x());
    arms.push_back(
        open_curve("arm" + std::to_string(k), {o, o + 0.2 * u + 0.02 * w, o + 0.35 * u}));
  }
  cases.push_back({"Y", arms, 1});
  for (const Case& c : cases) {
    Aligner al(mesh);
    const AlignReport r = al.align(c.curves);
    const Figures f = expect_aligned(c.name + " on an unstructured mesh", mesh, al, r);
    EXPECT_GE(f.min_quality, 0.3) << c.name;
    int junctions = 0;
    for (int v = 0; v < mesh.num_nodes(); ++v) {
      int on = 0;
      for (const CurveReport& cr : r.curves) on += lists(cr, v);
      junctions += on >= 2;
    }
    EXPECT_EQ(junctions, c.junctions) << c.name;
  }
}

// A network: wavy lines across the square, wall to wall, crossing each
// other and a ring. Every crossing and every end on the walls is a node of
// each curve there; with lines two elements apart near a crossing of three
// curves the slivers are unavoidable, and the report names them.
TEST(Junctions, ANetworkOfCrossingCurves) {
  const Mesh mesh = read("square.msh");
  for (int n : {2, 6}) {
    std::vector<CurveSpec> curves;
    for (int i = 1; i <= n; ++i) {
      const double a = double(i) / (n + 1);
      CurveSpec h, v;
      h.id = "h" + std::to_string(i);
      v.id = "v" + std::to_string(i);
      for (int k = 0; k <= 8; ++k) {
        const double s = k / 8.0;
        h.points.push_back({s, a + 0.03 * std::sin(3 * s + i)});
        v.points.push_back({a + 0.03 * std::sin(2 * s + i), s});
      }
      curves.push_back(h);
      curves.push_back(v);
    }
    CurveSpec ring = circle("ring", {0.5, 0.5}, 0.33, 24, 0.1);
    curves.push_back(ring);
    Aligner al(mesh);
    const AlignReport r = al.align(curves);
    const Figures f = expect_aligned(std::to_string(2 * n + 1) + " curves", mesh, al, r);
    // n x n crossings of the lines and 4 n ends on the walls, and where
    // the ring crosses the lines (all of them when n = 2).
    EXPECT_GE(r.meetings, n * n + 4 * n) << n;
    if (n == 2) EXPECT_EQ(r.meetings, 4 + 8 + 8);
    if (n == 2) EXPECT_GE(f.min_quality, 0.3);
    if (f.min_quality < 0.25 * 0.905) {
      ASSERT_FALSE(r.warnings.empty());
      EXPECT_NE(r.warnings[0].why.find("meet"), std::string::npos) << r.warnings[0].why;
    }
  }
}

}  // namespace ralign::e2e
