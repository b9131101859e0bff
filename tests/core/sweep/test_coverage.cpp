// Coverage and gaps (section 4.3): consecutive on-curve nodes in curve
// order must be joined by mesh edges.
#include <gtest/gtest.h>

#include <cmath>

#include "hand_run.hpp"
#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"
#include "sweep/coverage.hpp"

using namespace ralign;
using namespace ralign::test;

namespace {

int node(int n, int i, int j) { return j * (n + 1) + i; }

}  // namespace

// The row y = 0.5 of a 4 x 4 grid carries an open line from x = 0 to 1 (its
// ends at boundary nodes): every row node on it covers it; without the
// middle one there is one gap between its neighbours.
TEST(Coverage, AChainWithAMissingNodeHasOneGap) {
  HandRun run(triangulated_grid(4, 4, 0, 1, 0, 1), {open_curve("row", {{0, 0.5}, {1, 0.5}})});
  for (int i = 0; i <= 4; ++i) run.put_on_curve(node(4, i, 2), 0, 0, i / 4.0);
  for (int end : {0, 1}) {  // the ends are pinned points
    const int v = node(4, 4 * end, 2);
    run.state.role[v] = NodeRole::Pinned;
    run.state.place[v].pin = end;
  }
  std::vector<CurveReport> r = curve_reports(run.problem, run.state);
  EXPECT_TRUE(r[0].gaps.empty());
  EXPECT_EQ(r[0].coverage, 1.0);
  EXPECT_EQ(r[0].nodes_on_curve, 5);
  EXPECT_TRUE(fully_covered(r));

  run.state.role[node(4, 2, 2)] = NodeRole::Free;
  r = curve_reports(run.problem, run.state);
  ASSERT_EQ(r[0].gaps.size(), 1u);
  EXPECT_EQ(r[0].gaps[0].from_node, node(4, 1, 2));
  EXPECT_EQ(r[0].gaps[0].to_node, node(4, 3, 2));
  EXPECT_NEAR(r[0].gaps[0].arc_from, 0.25, 1e-9);
  EXPECT_NEAR(r[0].gaps[0].arc_to, 0.75, 1e-9);
  EXPECT_NEAR(r[0].coverage, 0.5, 1e-9);
  EXPECT_FALSE(fully_covered(r));
  EXPECT_FALSE(fully_covered(run.problem, run.state));
}

// An open curve whose end has no node is not covered up to that end.
TEST(Coverage, AnUncoveredEndIsAGap) {
  HandRun run(triangulated_grid(4, 4, 0, 1, 0, 1), {open_curve("row", {{0, 0.5}, {1, 0.5}})});
  for (int i = 0; i <= 3; ++i) run.put_on_curve(node(4, i, 2), 0, 0, i / 4.0);
  const std::vector<CurveReport> r = curve_reports(run.problem, run.state);
  ASSERT_EQ(r[0].gaps.size(), 1u);
  EXPECT_EQ(r[0].gaps[0].from_node, node(4, 3, 2));
  EXPECT_EQ(r[0].gaps[0].to_node, -1);
}

// A closed curve needs at least three nodes: two nodes and the edge
// between them cover it only once, not there and back.
TEST(Coverage, AClosedCurveOnTwoNodesIsNotCovered) {
  HandRun run(triangulated_grid(4, 4, 0, 1, 0, 1), {circle("loop", {0.5, 0.5}, 0.1, 8)});
  run.put_on_curve(node(4, 2, 2), 0, 0, 0.0);
  run.put_on_curve(node(4, 3, 2), 0, 4, 0.0);
  ASSERT_TRUE(run.ref.topo.has_edge(node(4, 2, 2), node(4, 3, 2)));
  const std::vector<CurveReport> r = curve_reports(run.problem, run.state);
  EXPECT_FALSE(r[0].gaps.empty());
  EXPECT_LT(r[0].coverage, 1.0);
  EXPECT_FALSE(fully_covered(r));
  EXPECT_FALSE(fully_covered(run.problem, run.state));
}

// A closed curve smaller than an element: with the default epsilon no
// three nodes are admissible on it, and the aligner must not call it
// aligned (it used to, with two on-curve nodes and one edge). The step's
// last resort, epsilon relaxed, puts three nodes on it without squashing a
// triangle.
TEST(Coverage, AClosedCurveSmallerThanAnElementIsNotAlignedOnTwoNodes) {
  const Mesh grid = triangulated_grid(10, 10, 0, 1, 0, 1);
  const std::vector<CurveSpec> speck = {circle("speck", {0.52, 0.47}, 0.03, 8)};
  AlignOptions strict;
  strict.tuning.relaxed_epsilon = 1;
  Aligner al(grid, strict);
  AlignReport r = al.align(speck);
  EXPECT_NE(r.status, AlignStatus::Aligned) << r.curves[0].nodes_on_curve << " nodes on it";
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(r.quality_after.inverted, 0);

  Aligner relaxed(grid);
  r = relaxed.align(speck);
  EXPECT_EQ(r.status, AlignStatus::Aligned) << r.message;
  EXPECT_TRUE(r.relaxed_epsilon);
  EXPECT_GE(r.curves[0].nodes_on_curve, 3);
  EXPECT_GE(r.quality_after.min, 0.5);
  EXPECT_TRUE(r.warnings.empty());
}
