// One sweep: an on-curve node moves along its curve; one whose place is no
// longer admissible is extracted (section 4.3) and held off the curves.
#include <gtest/gtest.h>

#include <cmath>

#include "curves/curve_search.hpp"
#include "hand_run.hpp"
#include "metric/objective.hpp"
#include "ralign/demo_cases.hpp"
#include "sweep/projecting_smoothing.hpp"
#include "sweep/sweep.hpp"

using namespace ralign;
using namespace ralign::test;

// The centre of the hexagon on a line through it, but off to one side:
// the sweep moves it along the line towards the symmetric place, lowering
// the objective, and it stays on the curve.
TEST(Sweep, OnCurveNodeMovesAlongItsCurve) {
  HandRun run(hexagon(), {open_curve("line", {{-2, 0.1}, {2, 0.1}})});
  run.put_on_curve(0, 0, 0, 0.45);  // x = -0.2
  LocalMesh local;
  const Vec2 before = run.pos(0);
  run.geometry->local_mesh(run.state, 0, local);
  const double value_before = objective_value(local, before, 1, 0.0);
  run.schedule.activate(0);
  const SweepStats st = sweep(run.problem, run.state, run.schedule);
  EXPECT_EQ(st.visited, 1);
  EXPECT_EQ(run.state.role[0], NodeRole::OnCurve);
  EXPECT_NEAR(distance_to_curve(run.curves[0], run.pos(0)), 0.0, 1e-12);
  EXPECT_GT(run.pos(0).x(), before.x() + 0.1);
  EXPECT_LT(objective_value(local, run.pos(0), 1, 0.0), value_before);
  EXPECT_GT(run.state.place[0].t, 0.45);
}

// The centre sits on a line just under the top edge, where no place is
// admissible: the sweep takes it off the curve, holds it off for
// Tuning::extract_hold sweeps and smooths it back towards the middle.
TEST(Sweep, InadmissibleOnCurveNodeIsExtracted) {
  HandRun run(hexagon(), {open_curve("line", {{-2, 0.8}, {2, 0.8}})});
  run.put_on_curve(0, 0, 0, 0.5);  // (0, 0.8)
  run.schedule.activate(0);
  const SweepStats st = sweep(run.problem, run.state, run.schedule);
  EXPECT_EQ(st.extracted, 1);
  EXPECT_EQ(run.state.role[0], NodeRole::Free);
  EXPECT_EQ(run.schedule.hold[0], run.options.tuning.extract_hold);
  EXPECT_LT(run.pos(0).y(), 0.8);
  // Held: the next visits smooth it without projecting it again.
  run.schedule.activate(0);
  sweep(run.problem, run.state, run.schedule);
  EXPECT_EQ(run.state.role[0], NodeRole::Free);
  EXPECT_EQ(run.schedule.hold[0], run.options.tuning.extract_hold - 1);
}

// The extractions of a run are counted (GapRepair::extracted used to be a
// count nothing ever set).
TEST(Sweep, ExtractionsAreCountedInTheRun) {
  // A closed curve (no points to pin) passing just under the top edge.
  CurveSpec big;
  big.id = "big";
  big.closed = true;
  for (int k = 0; k < 64; ++k)
    big.points.emplace_back(10 * std::sin(2 * M_PI * k / 64),
                            -9.2 + 10 * std::cos(2 * M_PI * k / 64));
  HandRun run(hexagon(), {big});
  run.put_on_curve(0, 0, 0, 0.0);  // (0, 0.8)
  run.schedule.activate(0);
  run.options.max_iterations = 2;
  const RunStats st = run_projecting_smoothing(run.problem, run.state, run.schedule);
  EXPECT_GE(st.extracted, 1);
}

// A boundary node allowed to slide stays on its straight boundary line.
TEST(Sweep, BoundaryNodeMovesAlongItsLine) {
  AlignOptions o;
  o.slide_boundary = true;
  Mesh m = triangulated_grid(4, 4, 0, 1, 0, 1);
  m.nodes[6].x() += 0.1;  // an interior node off centre pulls its boundary neighbours
  HandRun run(m, {}, o);
  ASSERT_EQ(run.state.role[2], NodeRole::OnBoundary);  // (0.5, 0) on the bottom side
  for (int k = 0; k < 5; ++k) {
    run.schedule.activate_all();
    sweep(run.problem, run.state, run.schedule);
  }
  EXPECT_EQ(run.pos(2).y(), 0.0);
  EXPECT_NE(run.pos(2).x(), 0.5);
  EXPECT_EQ(run.pos(0), Vec2(0, 0));  // corners stay
}
