// Gap repair (section 4.3): a relaxed epsilon first, then the forced
// projection of the paper's Fig. 4.
#include <gtest/gtest.h>

#include <algorithm>

#include "hand_run.hpp"
#include "ralign/demo_cases.hpp"
#include "sweep/coverage.hpp"
#include "sweep/gap_repair.hpp"

using namespace ralign;
using namespace ralign::test;

namespace {

// Node (i, j) of an n by n triangulated grid.
int node(int n, int i, int j) { return j * (n + 1) + i; }

// Nodes (1, 3) and (3, 3) of a 6 x 6 grid of the unit square on the line
// y = 0.5, with the node between them, (2, 3), free: one gap.
void two_chain_ends(HandRun& run) {
  for (int i : {1, 3}) {
    const int v = node(6, i, 3);
    const CubicSegment& s = run.curves[0].segments[0];
    run.put_on_curve(v, 0, 0, s.closest_t(run.pos(v)));
  }
}

std::vector<CurveReport> reports(const HandRun& run) {
  return curve_reports(run.problem, run.state);
}

int gaps_between(const std::vector<CurveReport>& r, int a, int b) {
  return static_cast<int>(std::count_if(r[0].gaps.begin(), r[0].gaps.end(), [&](const CurveGap& g) {
    return g.from_node == a && g.to_node == b;
  }));
}

}  // namespace

TEST(GapRepair, FirstRemedyIsATargetedProjectionWithARelaxedEpsilon) {
  HandRun run(triangulated_grid(6, 6, 0, 1, 0, 1),
              {open_curve("line", {{0.05, 0.5}, {0.95, 0.5}})});
  two_chain_ends(run);
  ASSERT_EQ(gaps_between(reports(run), node(6, 1, 3), node(6, 3, 3)), 1);
  GapRepair repair;
  EXPECT_EQ(repair_gaps(run.problem, run.state, run.schedule, reports(run), repair), 1);
  const int v = node(6, 2, 3);
  EXPECT_EQ(run.state.role[v], NodeRole::OnCurve);
  EXPECT_EQ(run.schedule.eps_scale[v], 0.5);  // halved in the gap's first sweep
  EXPECT_EQ(repair.forced, 0);
  EXPECT_EQ(gaps_between(reports(run), node(6, 1, 3), node(6, 3, 3)), 0);
}

// Fig. 4: a gap that persists past Tuning::Gaps::relax_sweeps gets the first
// node of the free path across it forced onto the curve inside the gap,
// held (role Forced) while its neighbours untangle.
TEST(GapRepair, PersistentGapGetsAForcedProjection) {
  AlignOptions o;
  o.tuning.gaps.relax_sweeps = 0;  // force at once
  HandRun run(triangulated_grid(6, 6, 0, 1, 0, 1), {open_curve("line", {{0.05, 0.5}, {0.95, 0.5}})},
              o);
  two_chain_ends(run);
  const double ka = curve_key(run.state.place[node(6, 1, 3)]);
  const double kb = curve_key(run.state.place[node(6, 3, 3)]);
  GapRepair repair;
  repair_gaps(run.problem, run.state, run.schedule, reports(run), repair);
  const int v = node(6, 2, 3);
  EXPECT_EQ(run.state.role[v], NodeRole::Forced);
  EXPECT_EQ(repair.forced, 1);
  EXPECT_GT(curve_key(run.state.place[v]), ka);
  EXPECT_LT(curve_key(run.state.place[v]), kb);
  EXPECT_NEAR(distance_to_curve(run.curves[0], run.pos(v)), 0.0, 1e-12);
  EXPECT_EQ(run.schedule.eps_scale[v], o.tuning.gaps.min_eps_scale);
  EXPECT_TRUE(run.schedule.active[v]);
}

// A forced projection that cannot be made is not counted: here the only
// node across the gap sits at the foot of a ramp too steep to be seen in
// the curves' plane, so it cannot be placed on the lifted curve.
TEST(GapRepair, ForcedProjectionThatGivesUpIsNotCounted) {
  Mesh ramp = triangulated_grid(10, 10, 0, 1, 0, 1);
  for (Vec3& p : ramp.nodes) p.z() = std::clamp((p.x() - 0.4) * 5.0, 0.0, 1.0);
  AlignOptions o;
  o.tuning.gaps.relax_sweeps = 0;
  o.feature_angle = 85;  // the ramp's 79-degree bends are no feature edges: its nodes are free
  HandRun run(ramp, {open_curve("line", {{0.05, 0.5}, {0.95, 0.5}})}, o);
  for (int i : {3, 5}) {
    const int v = node(10, i, 5);
    run.put_on_curve(v, 0, 0, run.curves[0].segments[0].closest_t(run.pos(v)));
  }
  const int across = node(10, 4, 5);
  ASSERT_FALSE(run.geometry->faces_curve_plane(run.state, across));
  ASSERT_EQ(gaps_between(reports(run), node(10, 3, 5), node(10, 5, 5)), 1);
  GapRepair repair;
  repair_gaps(run.problem, run.state, run.schedule, reports(run), repair);
  EXPECT_EQ(run.state.role[across], NodeRole::Free);
  EXPECT_EQ(repair.forced, 0);
}
