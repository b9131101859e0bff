// Curves that touch: ends on the domain boundary (straight and curved
// walls, given on it, just inside or just outside it), T, X and Y meetings
// of curves. Each is held to expect_aligned (which also checks that
// boundary nodes stay on the reference boundary) and to the meeting itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "e2e_support.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/errors.hpp"
#include "step/aligner_impl.hpp"

namespace ralign::e2e {
namespace {

// The node of the aligned mesh at x, or -1.
int node_at(const Aligner& al, const Vec2& x) {
  const Mesh m = al.current_mesh();
  for (int v = 0; v < m.num_nodes(); ++v)
    if ((m.xy(v) - x).norm() < 1e-9) return v;
  return -1;
}

// The report of the curve with this id.
const CurveReport& curve(const AlignReport& r, const std::string& id) {
  for (const CurveReport& c : r.curves)
    if (c.id == id) return c;
  throw std::runtime_error("no curve " + id);
}

bool lists(const CurveReport& c, int v) {
  return std::find(c.nodes.begin(), c.nodes.end(), v) != c.nodes.end();
}

}  // namespace

// An open curve ending on the fixed bottom side between two nodes: a
// boundary node moves along the side to take the end (an interior node
// squeezed against the side used to, with a sliver or a tangle).
TEST(CurvesThatTouch, EndOnAStraightWall) {
  const Mesh mesh = jittered_grid(30, 30, 0.25, 11u);
  Aligner al(mesh);
  const AlignReport r = al.align({open_curve("spike", {{0.35, 0.0}, {0.45, 0.3}, {0.62, 0.55}})});
  const Figures f = expect_aligned("end on a straight wall", mesh, al, r);
  EXPECT_GE(f.min_quality, 0.3);
  const int end = node_at(al, {0.35, 0.0});
  ASSERT_GE(end, 0);
  EXPECT_TRUE(al.impl().ref.topo.is_boundary_node[end]);
  EXPECT_EQ(r.snaps.size(), 0u);  // given on the wall: nothing to snap
}

// The same end given a little inside and a little outside the wall is
// snapped onto it, and the report says where and by how much.
TEST(CurvesThatTouch, EndNearAStraightWallIsSnappedOntoIt) {
  const Mesh mesh = jittered_grid(30, 30, 0.25, 11u);
  for (double y : {0.004, -0.004}) {  // an eighth of an element in and out
    Aligner al(mesh);
    const AlignReport r = al.align({open_curve("spike", {{0.35, y}, {0.45, 0.3}, {0.62, 0.55}})});
    const Figures f = expect_aligned("end near a straight wall", mesh, al, r);
    EXPECT_GE(f.min_quality, 0.3);
    ASSERT_EQ(r.snaps.size(), 1u) << "y = " << y;
    EXPECT_EQ(r.snaps[0].curve, "spike");
    EXPECT_EQ(r.snaps[0].point, 0);
    EXPECT_EQ(r.snaps[0].onto, "boundary");
    EXPECT_NEAR(r.snaps[0].distance, std::abs(y), 1e-12);
    EXPECT_GE(node_at(al, {0.35, 0.0}), 0);
  }
}

// A curve end well outside is still refused, naming the curve and the place.
TEST(CurvesThatTouch, EndWellOutsideIsRefused) {
  Aligner al(jittered_grid(30, 30, 0.25, 11u));
  try {
    al.align({open_curve("spike", {{0.35, -0.05}, {0.45, 0.3}, {0.62, 0.55}})});
    FAIL() << "expected a CurveError";
  } catch (const CurveError& e) {
    EXPECT_NE(std::string(e.what()).find("spike"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("leaves the mesh"), std::string::npos) << e.what();
  }
}

// Radial curves from the hole of an annulus (a curved wall, a 96-gon): the
// end given on the true circle (outside the polygon, its chord error), a
// little inside the mesh and a little inside the hole all end on a wall
// node, which stays on the wall's polygon.
TEST(CurvesThatTouch, EndsOnACurvedWall) {
  const Mesh mesh = annulus_mesh({0, 0}, 0.3, 1.0, 24, 96);
  for (double r0 : {0.3, 0.303, 0.297}) {
    for (double a : {0.1, 1.7, 3.3}) {
      const Vec2 u(std::cos(a), std::sin(a)), w(-u.y(), u.x());
      Aligner al(mesh);
      const AlignReport r =
          al.align({open_curve("ray", {r0 * u, 0.5 * u + 0.03 * w, 0.7 * u - 0.02 * w, 0.85 * u})});
      const Figures f = expect_aligned("end on a curved wall", mesh, al, r);
      EXPECT_GE(f.min_quality, 0.3) << "r0 " << r0 << " angle " << a;
      const int end = al.state().role.size() ? curve(r, "ray").nodes.front() : -1;
      ASSERT_GE(end, 0);
      EXPECT_TRUE(al.impl().ref.topo.is_boundary_node[end]) << "r0 " << r0 << " angle " << a;
    }
  }
}

// T: an open curve ending on a circle. The circle goes through the end's
// node too, and both are covered through it.
TEST(CurvesThatTouch, TJunction) {
  const Mesh mesh = jittered_grid(40, 40, 0.25, 3u);
  const CurveSpec ring = circle("ring", {0.5, 0.5}, 0.25, 24);
  const CurveSpec stem = open_curve("stem", {{0.5, 0.05}, {0.47, 0.15}, {0.5, 0.25}});
  Aligner al(mesh);
  const AlignReport r = al.align({ring, stem});
  const Figures f = expect_aligned("T", mesh, al, r);
  EXPECT_GE(f.min_quality, 0.3);
  const int joint = curve(r, "stem").nodes.back();
  EXPECT_TRUE(lists(curve(r, "ring"), joint));
  EXPECT_GE(r.meetings, 1);
}

// X: a line crossing a circle twice: a node at each crossing, on both.
TEST(CurvesThatTouch, XJunctions) {
  const Mesh mesh = jittered_grid(40, 40, 0.25, 4u);
  const CurveSpec ring = circle("ring", {0.5, 0.5}, 0.25, 24);
  const CurveSpec line = open_curve("line", {{0.1, 0.42}, {0.5, 0.47}, {0.9, 0.55}});
  Aligner al(mesh);
  const AlignReport r = al.align({ring, line});
  const Figures f = expect_aligned("X", mesh, al, r);
  EXPECT_GE(f.min_quality, 0.3);
  int shared = 0;
  for (int v : curve(r, "line").nodes) shared += lists(curve(r, "ring"), v);
  EXPECT_EQ(shared, 2);
}

// Y: three open curves given with one common end.
TEST(CurvesThatTouch, YJunction) {
  const Mesh mesh = jittered_grid(40, 40, 0.25, 5u);
  const Vec2 o(0.52, 0.47);
  std::vector<CurveSpec> arms;
  for (int k = 0; k < 3; ++k) {
    const double a = 0.4 + 2 * M_PI * k / 3;
    const Vec2 u(std::cos(a), std::sin(a)), w(-u.y(), u.x());
    arms.push_back(
        open_curve("arm" + std::to_string(k), {o, o + 0.2 * u + 0.02 * w, o + 0.35 * u}));
  }
  Aligner al(mesh);
  const AlignReport r = al.align(arms);
  const Figures f = expect_aligned("Y", mesh, al, r);
  EXPECT_GE(f.min_quality, 0.3);
  const int joint = node_at(al, o);
  ASSERT_GE(joint, 0);
  for (const CurveReport& c : r.curves) EXPECT_TRUE(lists(c, joint)) << c.id;
}

// A Y given carelessly: the ends meet within a tenth of an element, not
// exactly; they are snapped together and the snaps reported.
TEST(CurvesThatTouch, NearlyMeetingEndsAreJoined) {
  const Mesh mesh = jittered_grid(40, 40, 0.25, 5u);
  const Vec2 o(0.52, 0.47);
  std::vector<CurveSpec> arms;
  for (int k = 0; k < 3; ++k) {
    const double a = 0.4 + 2 * M_PI * k / 3;
    const Vec2 u(std::cos(a), std::sin(a));
    arms.push_back(open_curve("arm" + std::to_string(k), {o + 0.001 * u, o + 0.35 * u}));
  }
  Aligner al(mesh);
  const AlignReport r = al.align(arms);
  expect_aligned("nearly meeting", mesh, al, r);
  EXPECT_EQ(r.snaps.size(), 2u);
  const int joint = curve(r, "arm0").nodes.front();
  for (const CurveReport& c : r.curves) EXPECT_TRUE(lists(c, joint)) << c.id;
}

// A curve that follows the bottom wall for a while (from its end, or from
// a corner of it), then leaves it at a corner: the boundary nodes along the
// wall interpolate that stretch (the wall's edges cover it), the corner
// where it leaves is a boundary node, and interior nodes take the rest.
TEST(CurvesThatTouch, CurveAlongAWallForPartOfItsLength) {
  const Mesh mesh = jittered_grid(30, 30, 0.25, 12u);
  for (bool from_inside : {false, true}) {
    CurveSpec c =
        from_inside
            ? open_curve("hug", {{0.1, 0.3},
                                 {0.2, 0.0},
                                 {0.35, 0.0},
                                 {0.5, 0.0},
                                 {0.62, 0.09},
                                 {0.72, 0.25},
                                 {0.8, 0.42}})
            : open_curve(
                  "hug",
                  {{0.2, 0.0}, {0.35, 0.0}, {0.5, 0.0}, {0.62, 0.09}, {0.72, 0.25}, {0.8, 0.42}});
    c.corners = from_inside ? std::vector<int>{1, 3} : std::vector<int>{2};
    Aligner al(mesh);
    const AlignReport r = al.align({c});
    const Figures f = expect_aligned("along a wall", mesh, al, r);
    EXPECT_GE(f.min_quality, 0.3);
    int on_wall = 0;
    for (int v : curve(r, "hug").nodes) on_wall += al.impl().ref.topo.is_boundary_node[v];
    EXPECT_GE(on_wall, 10) << "the bottom side from x = 0.2 to 0.5 holds 10 nodes";
    EXPECT_EQ(al.state().curves[0].wall_runs.size(), 1u);
  }
}

// A natural spline through points on the wall overshoots it between them
// (here by a fifth of an element, outside the domain): that stretch is
// neither on the wall nor inside the mesh, and the report says it is not
// covered, with a valid mesh.
TEST(CurvesThatTouch, ASplineStrayingOutsideTheWallIsReportedNotCovered) {
  const Mesh mesh = jittered_grid(30, 30, 0.25, 12u);
  Aligner al(mesh);
  const AlignReport r = al.align({open_curve(
      "hug", {{0.2, 0.0}, {0.35, 0.0}, {0.5, 0.0}, {0.62, 0.09}, {0.72, 0.25}, {0.8, 0.42}})});
  EXPECT_EQ(r.status, AlignStatus::Incomplete);
  EXPECT_NE(r.message.find("hug"), std::string::npos);
  EXPECT_EQ(r.quality_after.inverted, 0);
}

}  // namespace ralign::e2e

namespace ralign::e2e {

// A figure eight given as one curve (issue 27, finding 6) is refused at its
// crossing, the aligner as it was; its two-curve form, two loops meeting in
// an X, aligns.
TEST(CurvesThatTouch, AFigureEightIsRefusedAndItsTwoCurveFormAligns) {
  const Mesh mesh = jittered_grid(40, 40, 0.25, 4u);
  const Vec2 o(0.5, 0.5);
  std::vector<Vec2> eight, upper, lower;
  for (int k = 0; k < 32; ++k) {
    const double t = 2 * M_PI * (k + 0.5) / 32;
    eight.push_back(o + Vec2(0.3 * std::sin(t), 0.2 * std::sin(t) * std::cos(t)));
  }
  CurveSpec one = open_curve("eight", eight);
  one.closed = true;
  Aligner al(mesh);
  try {
    al.align({one});
    ADD_FAILURE() << "a figure eight was accepted";
  } catch (const CurveError& e) {
    EXPECT_NE(std::string(e.what()).find("curve 'eight': crosses itself near (0.5, 0.5)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(al.state().aligned);
  // The same geometry as two curves crossing at the waist in an X, joined at
  // their ends (the eight's leftmost and rightmost points).
  const Vec2 left = o + Vec2(-0.3, 0), right = o + Vec2(0.3, 0);
  upper = {left};
  for (int k = 24; k < 40; ++k) upper.push_back(eight[k % 32]);
  upper.push_back(right);
  lower = {right};
  for (int k = 8; k < 24; ++k) lower.push_back(eight[k]);
  lower.push_back(left);
  const CurveSpec a = open_curve("rising", upper), b = open_curve("falling", lower);
  const AlignReport r = al.align({a, b});
  const Figures f = expect_aligned("figure eight as two curves", mesh, al, r);
  EXPECT_GE(f.min_quality, 0.2);
  EXPECT_LT(r.iterations, AlignOptions{}.max_iterations);
}

}  // namespace ralign::e2e
