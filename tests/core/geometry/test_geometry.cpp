// The local chart of a node: plane meshes, and surfaces seen through the
// curves' plane or a node's own tangent plane.
#include <gtest/gtest.h>

#include <algorithm>

#include "hand_run.hpp"
#include "ralign/demo_cases.hpp"

using namespace ralign;
using namespace ralign::test;

TEST(Geometry, PlaneChartIsThePlaneAndPlacingTouchesTheNode) {
  HandRun run(hexagon(), {});
  const Chart c = run.geometry->chart_of(run.state, 0);
  EXPECT_TRUE(c.curve_plane);
  EXPECT_FALSE(run.state.touched[0]);
  ASSERT_TRUE(run.geometry->place(run.state, 0, Vec2(0.1, 0.2)));
  EXPECT_EQ(run.pos(0), Vec2(0.1, 0.2));
  EXPECT_EQ(run.geometry->position(run.state, 0), Vec3(0.1, 0.2, 0));
  EXPECT_TRUE(run.state.touched[0]);
  EXPECT_EQ(run.state.touched_nodes, std::vector<int>{0});
  EXPECT_TRUE(run.state.pos3.empty());
}

namespace {

// A 10 x 10 grid of the unit square folded into a ramp 79 degrees steep
// between x = 0.4 and 0.6.
Mesh ramp() {
  Mesh m = triangulated_grid(10, 10, 0, 1, 0, 1);
  for (Vec3& p : m.nodes) p.z() = std::clamp((p.x() - 0.4) * 5.0, 0.0, 1.0);
  return m;
}

}  // namespace

TEST(Geometry, SurfaceNodesAreLiftedOntoTheSurface) {
  HandRun run(ramp(), {});
  const int flat = 2 * 11 + 2;  // (0.2, 0.2)
  ASSERT_TRUE(run.geometry->faces_curve_plane(run.state, flat));
  ASSERT_TRUE(run.geometry->place(run.state, flat, Vec2(0.23, 0.21)));
  EXPECT_EQ(run.geometry->position(run.state, flat), Vec3(0.23, 0.21, 0));
  // Off the surface there is nothing to lift onto: the node stays put.
  const int other = 3 * 11 + 2;
  EXPECT_FALSE(run.geometry->place(run.state, other, Vec2(1.5, 0.3)));
  EXPECT_FALSE(run.state.touched[other]);
}

// The foot of the ramp is too steep to be seen in the curves' plane: its
// chart is its own tangent plane, with the node at the origin, and a point
// of that plane goes back onto the surface by closest point.
TEST(Geometry, SteepNodesUseTheirTangentPlane) {
  HandRun run(ramp(), {});
  const int foot = 5 * 11 + 4;  // (0.4, 0.5)
  const Chart c = run.geometry->chart_of(run.state, foot);
  ASSERT_FALSE(c.curve_plane);
  LocalMesh local;
  EXPECT_EQ(run.geometry->local_mesh(run.state, foot, c, local), Vec2::Zero());
  EXPECT_EQ(local.size(), 6);
  ASSERT_TRUE(run.geometry->place(run.state, foot, c, Vec2(0.01, 0.0)));
  const Vec3 x = run.geometry->position(run.state, foot);
  const double z = std::clamp((x.x() - 0.4) * 5.0, 0.0, 1.0);
  EXPECT_NEAR(x.z(), z, 1e-12);  // on the reference surface
}
