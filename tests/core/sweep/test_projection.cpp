// Projection of one node (section 4.2): projectable, admissible or not.
#include <gtest/gtest.h>

#include "curves/curve_search.hpp"
#include "hand_run.hpp"
#include "sweep/projection.hpp"

using namespace ralign;
using namespace ralign::test;

TEST(Projection, CentreOfAHexagonGoesToTheBestAdmissiblePlaceOnALine) {
  HandRun run(hexagon(), {open_curve("line", {{-2, 0.1}, {2, 0.1}})});
  LocalMesh local;
  run.geometry->local_mesh(run.state, 0, local);
  CurveCandidate best;
  std::vector<SegmentRef> scratch;
  ASSERT_TRUE(best_projection(run.problem, run.state, run.schedule, 0, local, best, scratch));
  EXPECT_EQ(best.curve, 0);
  EXPECT_NEAR(best.x.y(), 0.1, 1e-12);  // on the line
  EXPECT_NEAR(best.x.x(), 0.0, 1e-3);   // the symmetric place is the minimum
  const double eps = admissible_epsilon(run.problem, run.state, run.schedule, 0, local);
  EXPECT_TRUE(admissible(local, best.x, eps));
}

// A line just under the top edge: wherever the centre goes on it, the top
// triangle is nearly flat, so no place is admissible and the node is not
// projectable; the forced position still exists (section 4.3).
TEST(Projection, NoAdmissiblePlaceMeansNotProjectable) {
  HandRun run(hexagon(), {open_curve("line", {{-2, 0.8}, {2, 0.8}})});
  LocalMesh local;
  run.geometry->local_mesh(run.state, 0, local);
  CurveCandidate best;
  std::vector<SegmentRef> scratch;
  EXPECT_FALSE(best_projection(run.problem, run.state, run.schedule, 0, local, best, scratch));
  const CurveCandidate forced = forced_position(run.problem, run.state, 0, 0, 0.0, 1.0);
  ASSERT_EQ(forced.curve, 0);
  EXPECT_NEAR(forced.x.y(), 0.8, 1e-12);
  EXPECT_GT(min_sigma(local, forced.x), 0.0);  // valid, just not admissible
}

// Relaxing epsilon near a gap (the schedule's eps_scale) makes the same
// line admissible.
TEST(Projection, RelaxedEpsilonAdmitsAPlace) {
  HandRun run(hexagon(), {open_curve("line", {{-2, 0.8}, {2, 0.8}})});
  run.schedule.eps_scale[0] = 0.1;
  LocalMesh local;
  run.geometry->local_mesh(run.state, 0, local);
  CurveCandidate best;
  std::vector<SegmentRef> scratch;
  EXPECT_TRUE(best_projection(run.problem, run.state, run.schedule, 0, local, best, scratch));
}

// A curve whose Bezier boxes miss R_q is not a candidate at all.
TEST(Projection, FarCurveIsNoCandidate) {
  HandRun run(hexagon(), {open_curve("far", {{5, 5}, {6, 5}})});
  LocalMesh local;
  run.geometry->local_mesh(run.state, 0, local);
  CurveCandidate best;
  std::vector<SegmentRef> scratch;
  EXPECT_FALSE(best_projection(run.problem, run.state, run.schedule, 0, local, best, scratch));
  EXPECT_TRUE(scratch.empty());
}
