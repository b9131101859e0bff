// The warm start: on-curve nodes carried to the moved curves, the motion
// spread over a band, chain nodes that drift too far let go.
#include <gtest/gtest.h>

#include <cmath>

#include "hand_run.hpp"
#include "ralign/demo_cases.hpp"
#include "step/single_solve.hpp"
#include "sweep/warm_start.hpp"

using namespace ralign;
using namespace ralign::test;

namespace {

// A cold alignment of the circle on a 20 x 20 grid, as the committed state.
AlignmentState aligned_to(const Mesh& mesh, const CurveSpec& c) {
  HandRun cold(mesh, {c});
  StartImage image = load_image(*cold.geometry, cold.start);
  Step s =
      solve_in_place(cold.ref, cold.options, *cold.geometry, cold.curves, cold.start, image, false);
  EXPECT_EQ(s.report.status, AlignStatus::Aligned);
  AlignmentState out = cold.start;
  apply_change(out, std::move(s.change));
  return out;
}

}  // namespace

TEST(WarmStart, ChainNodesAreCarriedToTheirParametersOnTheMovedCurve) {
  const Mesh mesh = triangulated_grid(20, 20, 0, 1, 0, 1);
  const AlignmentState before = aligned_to(mesh, circle("disc", {0.5, 0.5}, 0.3, 24));
  const Vec2 shift(0.01, 0.0);  // a fifth of an element
  HandRun run(mesh, {circle("disc", Vec2(0.5, 0.5) + shift, 0.3, 24)}, {}, &before);
  EXPECT_GT(carry_to_moved_curves(run.problem, run.state, run.schedule), 0);
  int carried = 0;
  for (int v : run.problem.start_curve_nodes) {
    ASSERT_EQ(run.state.role[v], NodeRole::OnCurve);
    EXPECT_EQ(run.state.place[v].segment, before.place[v].segment);
    EXPECT_EQ(run.state.place[v].t, before.place[v].t);
    const Vec2 moved = run.pos(v) - before.positions[v].head<2>();
    EXPECT_NEAR(moved.x(), shift.x(), 1e-9);  // the circle moved rigidly: so do its nodes
    EXPECT_NEAR(moved.y(), shift.y(), 1e-9);
    EXPECT_TRUE(run.schedule.active[v]);
    ++carried;
  }
  EXPECT_GT(carried, 20);
  // The band around the chain follows part of the way, the far mesh not at all.
  const int far = 0;  // the corner (0, 0)
  EXPECT_EQ(run.pos(far), Vec2(0, 0));
}

// Moved by two elements, the chain nodes would drift past Tuning::Warm::slip
// from their reference positions: they let go, free at their reference
// positions, and the run projects the curve afresh.
TEST(WarmStart, ChainNodesThatDriftTooFarLetGo) {
  const Mesh mesh = triangulated_grid(20, 20, 0, 1, 0, 1);
  const AlignmentState before = aligned_to(mesh, circle("disc", {0.5, 0.5}, 0.3, 24));
  HandRun run(mesh, {circle("disc", {0.6, 0.5}, 0.3, 24)}, {}, &before);
  carry_to_moved_curves(run.problem, run.state, run.schedule);
  int released = 0;
  for (int v : run.problem.start_curve_nodes) {
    if (run.state.role[v] != NodeRole::Free) continue;
    EXPECT_EQ(run.pos(v), mesh.xy(v));
    ++released;
  }
  EXPECT_GT(released, 10);
}

// A curve that is gone from the document frees its nodes.
TEST(WarmStart, NodesOfARemovedCurveAreFreed) {
  const Mesh mesh = triangulated_grid(20, 20, 0, 1, 0, 1);
  const AlignmentState before = aligned_to(mesh, circle("disc", {0.5, 0.5}, 0.3, 24));
  const CurveSpec other = circle("other", {0.5, 0.5}, 0.2, 24);
  HandRun run(mesh, {other}, {}, &before);
  carry_to_moved_curves(run.problem, run.state, run.schedule);
  for (int v : run.problem.start_curve_nodes) EXPECT_EQ(run.state.role[v], NodeRole::Free);
}
