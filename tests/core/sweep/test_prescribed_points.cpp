// Points that must be mesh nodes (section 4.3): the ends of an open curve,
// corners, prescribed points.
#include <gtest/gtest.h>

#include "hand_run.hpp"
#include "metric/objective.hpp"
#include "ralign/demo_cases.hpp"
#include "sweep/prescribed_points.hpp"

using namespace ralign;
using namespace ralign::test;

namespace {

// The node pinned at point q of curve c, or -1.
int pinned_node(const MeshState& s, int c, int q) {
  for (int v = 0; v < s.num_nodes(); ++v)
    if (s.role[v] == NodeRole::Pinned && s.place[v].curve == c && s.place[v].pin == q) return v;
  return -1;
}

}  // namespace

// The prescribed point lies inside a triangle, off every node: the node
// chosen is moved exactly there, and its local mesh stays valid.
TEST(PrescribedPoints, TheBestNearbyNodeTakesThePoint) {
  CurveSpec c = open_curve("wave", {{0.12, 0.3}, {0.47, 0.52}, {0.88, 0.61}});
  c.prescribed = {1};
  HandRun run(triangulated_grid(10, 10, 0, 1, 0, 1), {c});
  EXPECT_EQ(pin_points(run.problem, run.state, run.schedule), 3);  // two ends and the point
  for (int q : {0, 1, 2}) {
    const int v = pinned_node(run.state, 0, q);
    ASSERT_GE(v, 0) << "point " << q;
    EXPECT_EQ(run.pos(v), run.curves[0].points[q]);
    LocalMesh local;
    run.geometry->local_mesh(run.state, v, local);
    EXPECT_GT(min_quality(local, run.pos(v)), 0.2);
    EXPECT_TRUE(run.schedule.active[v]);
  }
  EXPECT_EQ(pin_points(run.problem, run.state, run.schedule), 0);  // all met already
}

// Two curves prescribing the same point get one node, pinned for both.
TEST(PrescribedPoints, APointOfTwoCurvesIsOneNode) {
  CurveSpec a = open_curve("a", {{0.1, 0.1}, {0.53, 0.48}, {0.9, 0.9}});
  CurveSpec b = open_curve("b", {{0.1, 0.9}, {0.53, 0.48}, {0.9, 0.1}});
  a.prescribed = b.prescribed = {1};
  HandRun run(triangulated_grid(10, 10, 0, 1, 0, 1), {a, b});
  pin_points(run.problem, run.state, run.schedule);
  const int v = pinned_node(run.state, 0, 1);
  ASSERT_GE(v, 0);
  EXPECT_EQ(pinned_node(run.state, 1, 1), -1);   // not a second node ...
  ASSERT_EQ(run.state.extra_places.size(), 1u);  // ... but a second place of the same one
  EXPECT_EQ(run.state.extra_places[0].first, v);
  EXPECT_EQ(run.state.extra_places[0].second.curve, 1);
  EXPECT_EQ(run.state.extra_places[0].second.pin, 1);
}
