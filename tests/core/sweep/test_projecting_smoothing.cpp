// The projecting/smoothing run: it never ends tangled, restoring the best
// valid state it has seen when its last sweep leaves inverted triangles.
#include <gtest/gtest.h>

#include "hand_run.hpp"
#include "ralign/demo_cases.hpp"
#include "sweep/coverage.hpp"
#include "sweep/projecting_smoothing.hpp"
#include "sweep/sweep.hpp"

using namespace ralign;
using namespace ralign::test;

// The open curve ends exactly on the fixed bottom side, between two of its
// nodes. The only movable nodes near that end are interior ones: pinning
// one there flattens its triangle against the side, which no sweep can
// undo (the pinned node and the side's nodes do not move). The run never
// reaches a valid covered state, so it restores the starting one, and
// says so.
TEST(ProjectingSmoothing, RestoresTheStartWhenNoValidStateIsReached) {
  HandRun run(triangulated_grid(10, 10, 0, 1, 0, 1),
              {open_curve("spike", {{0.35, 0.0}, {0.5, 0.3}, {0.62, 0.55}})});
  run.schedule.activate_all();
  const RunStats st = run_projecting_smoothing(run.problem, run.state, run.schedule);
  EXPECT_TRUE(st.restored);
  EXPECT_FALSE(st.covered);
  EXPECT_EQ(st.inverted, 0);
  EXPECT_EQ(count_inverted(run.problem, run.state), 0);
  int differ = 0;
  for (int v = 0; v < run.state.num_nodes(); ++v)
    differ += run.pos(v) != run.ref.mesh.xy(v) || run.state.role[v] != run.start.role[v];
  EXPECT_EQ(differ, 0);
}

// The same curve ending inside the mesh aligns, with no restore.
TEST(ProjectingSmoothing, TheSameCurveEndingInsideAligns) {
  HandRun run(triangulated_grid(10, 10, 0, 1, 0, 1),
              {open_curve("spike", {{0.35, 0.12}, {0.5, 0.3}, {0.62, 0.55}})});
  run.schedule.activate_all();
  const RunStats st = run_projecting_smoothing(run.problem, run.state, run.schedule);
  EXPECT_FALSE(st.restored);
  EXPECT_TRUE(st.covered);
  EXPECT_EQ(st.inverted, 0);
  EXPECT_TRUE(fully_covered(curve_reports(run.problem, run.state)));
}
