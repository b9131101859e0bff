#include <gtest/gtest.h>

#include <cmath>
#include <type_traits>

#include "mesh/plane_frame.hpp"
#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/errors.hpp"
#include "step/aligner_impl.hpp"

using namespace ralign;

namespace {

CurveSpec circle(const std::string& id, Vec2 centre, double r, int n) {
  CurveSpec c;
  c.id = id;
  c.closed = true;
  for (int k = 0; k < n; ++k)
    c.points.emplace_back(centre.x() + r * std::cos(2 * M_PI * k / n),
                          centre.y() + r * std::sin(2 * M_PI * k / n));
  return c;
}

void expect_aligned(const Aligner& al, const AlignReport& r) {
  EXPECT_EQ(r.status, AlignStatus::Aligned) << r.message;
  for (const CurveReport& c : r.curves) {
    EXPECT_DOUBLE_EQ(c.coverage, 1.0) << c.id;
    EXPECT_TRUE(c.gaps.empty()) << c.id;
    EXPECT_EQ(c.pinned_met, c.pinned_total) << c.id;
  }
  EXPECT_EQ(count_inverted(al.current_mesh()), 0);
}

}  // namespace

TEST(Aligner, AlignsACircleInAGrid) {
  Aligner al(triangulated_grid(30, 30, 0, 1, 0, 1));
  const AlignReport r = al.align({circle("c", Vec2(0.5, 0.5), 0.27, 24)});
  expect_aligned(al, r);
  EXPECT_GT(r.quality_after.min, 0.3);
  EXPECT_GT(r.curves[0].nodes_on_curve, 20);
  // On-curve nodes sit on the circle (the spline is within ~1e-4 of it).
  for (int v : r.curves[0].nodes)
    EXPECT_NEAR((al.current_mesh().xy(v) - Vec2(0.5, 0.5)).norm(), 0.27, 2e-4);
}

TEST(Aligner, BoundaryNodesStayFixedByDefault) {
  const Mesh grid = triangulated_grid(20, 20, 0, 1, 0, 1);
  Aligner al(grid);
  al.align({circle("c", Vec2(0.5, 0.5), 0.3, 20)});
  const Mesh m = al.current_mesh();
  for (int v = 0; v < m.num_nodes(); ++v) {
    if (al.impl().ref.topo.is_boundary_node[v]) {
      EXPECT_EQ(m.nodes[v], grid.nodes[v]);
    }
  }
}

TEST(Aligner, CurveLeavingTheMeshIsAnErrorNamingIt) {
  Aligner al(triangulated_grid(10, 10, 0, 1, 0, 1));
  try {
    al.align({circle("escapee", Vec2(0.9, 0.5), 0.3, 12)});
    FAIL() << "expected CurveError";
  } catch (const CurveError& e) {
    EXPECT_NE(std::string(e.what()).find("escapee"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(al.state().aligned);
}

TEST(Aligner, WarmStartFollowsAMovingCurve) {
  Aligner al(triangulated_grid(40, 40, 0, 1, 0, 1));
  expect_aligned(al, al.align({circle("c", Vec2(0.4, 0.5), 0.2, 24)}));
  for (int step = 1; step <= 10; ++step) {
    const AlignReport r = al.advance({circle("c", Vec2(0.4 + 0.02 * step, 0.5), 0.2, 24)});
    expect_aligned(al, r);
    EXPECT_TRUE(r.warm_start);
  }
}

TEST(Aligner, SolveIsPureAndIncompleteStepsDoNotCommit) {
  Aligner al(triangulated_grid(20, 20, 0, 1, 0, 1));
  expect_aligned(al, al.align({circle("c", Vec2(0.5, 0.5), 0.25, 16)}));
  const AlignmentState before = al.state();
  // A tiny circle, much smaller than an element, with 8 prescribed points:
  // they cannot all be distinct nodes joined by edges.
  CurveSpec tiny = circle("tiny", Vec2(0.52, 0.51), 0.004, 8);
  tiny.prescribed = {0, 1, 2, 3, 4, 5, 6, 7};
  AlignOptions o = al.options();
  o.max_iterations = 6;
  al.set_options(o);
  const AlignReport r = al.advance({tiny});
  EXPECT_NE(r.status, AlignStatus::Aligned);
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(al.state().positions, before.positions);
}

TEST(Aligner, CommitAppliesAStepsChangeAndGivesBackItsUndo) {
  const Mesh grid = triangulated_grid(20, 20, 0, 1, 0, 1);
  Aligner al(grid), twin(grid);
  expect_aligned(al, al.align({circle("c", Vec2(0.5, 0.5), 0.25, 16)}));
  // A warm step first, so that the image warm steps run on is loaded: the
  // commits below must keep it in step with the committed state.
  expect_aligned(al, al.advance({circle("c", Vec2(0.51, 0.5), 0.25, 16)}));
  const AlignmentState stepped = al.state();
  Step next = al.step({circle("c", Vec2(0.53, 0.5), 0.25, 16)}, Start::Warm);
  ASSERT_EQ(next.report.status, AlignStatus::Aligned);
  EXPECT_EQ(al.state().positions, stepped.positions);  // a step changes nothing by itself
  AlignmentState expected = stepped;
  apply_change(expected, next.change);
  // The change lists what differs, no more (the boundary, far from the circle, is not in it).
  EXPECT_EQ(next.change.size(), change_between(stepped, expected).size());
  EXPECT_LT(next.change.size(), grid.num_nodes());
  StateChange undo = al.commit(std::move(next.change));
  EXPECT_EQ(al.state().positions, expected.positions);
  EXPECT_EQ(al.state().triangle_quality, expected.triangle_quality);
  // The undo gives the state back bit for bit, and the next warm step
  // starts from the committed state as from a whole commit of it.
  AlignmentState back = al.state();
  const StateChange redo = apply_change(back, undo);
  EXPECT_EQ(back.positions, stepped.positions);
  EXPECT_EQ(back.triangle_quality, stepped.triangle_quality);
  EXPECT_EQ(back.role, stepped.role);
  al.commit(std::move(undo));
  EXPECT_EQ(al.state().positions, stepped.positions);
  al.commit(redo);
  twin.commit(expected);
  const auto c = circle("c", Vec2(0.54, 0.5), 0.25, 16);
  expect_aligned(al, al.advance({c}));
  twin.advance({c});
  EXPECT_EQ(al.state().positions, twin.state().positions);
  EXPECT_EQ(al.state().triangle_quality, twin.state().triangle_quality);
}

TEST(Aligner, AStopCheckCancelsBetweenSweepsAndNothingIsCommitted) {
  static_assert(!std::is_base_of_v<InputError, Cancelled>, "a cancelled solve is not bad input");
  Aligner al(triangulated_grid(30, 30, 0, 1, 0, 1));
  expect_aligned(al, al.align({circle("c", Vec2(0.45, 0.5), 0.25, 24)}));
  const AlignmentState before = al.state();
  const std::vector<CurveSpec> moved = {circle("c", Vec2(0.55, 0.5), 0.25, 24)};

  int polls = 0;
  const StopCheck second_poll = [&] { return ++polls == 2; };
  EXPECT_THROW(al.advance(moved, second_poll), Cancelled);
  EXPECT_EQ(polls, 2);  // it stopped at the first poll that said so
  EXPECT_EQ(al.state().positions, before.positions);
  EXPECT_THROW(al.align(moved, [] { return true; }), Cancelled);
  EXPECT_EQ(al.state().positions, before.positions);

  // A check that never stops is polled before every sweep.
  polls = 0;
  const AlignReport r = al.advance(moved, [&] { return ++polls < 0; });
  expect_aligned(al, r);
  EXPECT_GE(polls, r.iterations);
}

TEST(Aligner, NacaPaperCase) {
  for (double aoa : {0.0, 30.0}) {
    Aligner al(naca0012_grid());
    const AlignReport r = al.align({naca0012_curve(aoa, false)});
    expect_aligned(al, r);
    EXPECT_GE(r.quality_after.min, aoa == 0 ? 0.357 : 0.44);
  }
}

// The pitching NACA0012 of the service demo, warm step after warm step: a
// step keeps at least 0.85 of the minimum quality it started from unless a
// cold alignment of the same curves does no better, so no step is much
// worse than cold (before that guard the worst step reached 0.301, cold
// 0.393).
TEST(Aligner, WarmPitchingStaysNearColdQuality) {
  Aligner al(naca0012_grid());
  expect_aligned(al, al.align({naca0012_curve(0, true)}));
  double worst = 1;
  for (int step = 1; step <= 60; ++step) {
    const std::vector<CurveSpec> curves = {naca0012_curve(step <= 30 ? step : 60 - step, true)};
    const double cold_min = al.solve(curves, Start::Cold).report.quality_after.min;
    const AlignReport r = al.advance(curves);
    expect_aligned(al, r);
    EXPECT_GE(r.quality_after.min, std::min(0.85 * r.quality_before.min, cold_min) - 1e-12)
        << "step " << step;
    worst = std::min(worst, r.quality_after.min);
  }
  EXPECT_GE(worst, 0.35);
}

// A triangle whose three nodes are all on the boundary, turned over: no
// node that may move can untangle it, so every solve is rejected (issue 27,
// finding 8). The step then changes nothing, and its report gives the
// figures of the mesh it leaves, not those of the tangled mesh it reached.
TEST(Aligner, ARejectedStepReportsTheMeshItLeaves) {
  Mesh grid = triangulated_grid(4, 4, 0, 1, 0, 1);
  grid.nodes[4] = Vec3(0.8, 0.2, 0);  // the corner (1, 0) across the diagonal of its triangle
  Aligner al(grid);
  ASSERT_EQ(al.reference_inverted(), 1);
  const Step s = al.step({circle("c", Vec2(0.45, 0.5), 0.2, 12)}, Start::Cold);
  ASSERT_EQ(s.report.status, AlignStatus::Rejected) << s.report.message;
  const QualitySummary& left = al.state().quality;
  EXPECT_EQ(s.report.quality_after.count, left.count);
  EXPECT_EQ(s.report.quality_after.inverted, left.inverted);
  EXPECT_EQ(s.report.quality_after.min, left.min);
  EXPECT_EQ(s.report.quality_after.mean, left.mean);
  EXPECT_EQ(s.change.size(), 0);
  EXPECT_EQ(al.solve({circle("c", Vec2(0.45, 0.5), 0.2, 12)}, Start::Cold).state.positions,
            al.state().positions);
}

// A plane mesh off z = 0 (issue 27, finding 3) is the same plane mesh: at
// z = 1 it is aligned in its plane, node for node as at z = 0, in as many
// sweeps, and every node keeps its z.
TEST(Aligner, APlaneMeshOffZeroIsAlignedAsAPlane) {
  const Mesh flat = triangulated_grid(30, 30, 0, 1, 0, 1);
  Mesh lifted = flat;
  for (Vec3& p : lifted.nodes) p.z() = 1;
  const CurveSpec c = circle("c", Vec2(0.5, 0.5), 0.27, 24);
  Aligner at0(flat), at1(lifted);
  EXPECT_TRUE(at1.impl().ref.planar);
  const Alignment a0 = at0.solve({c}, Start::Cold), a1 = at1.solve({c}, Start::Cold);
  expect_aligned(at1, a1.report);
  EXPECT_EQ(a1.report.iterations, a0.report.iterations);
  EXPECT_LT(a1.report.iterations, AlignOptions{}.max_iterations);
  EXPECT_EQ(a1.report.quality_after.min, a0.report.quality_after.min);
  ASSERT_EQ(a1.state.positions.size(), a0.state.positions.size());
  for (size_t v = 0; v < a0.state.positions.size(); ++v) {
    EXPECT_EQ(a1.state.positions[v].head<2>(), a0.state.positions[v].head<2>()) << v;
    EXPECT_EQ(a1.state.positions[v].z(), 1.0) << v;
  }
}

// A plane mesh in a tilted plane is aligned in that plane's coordinates, as
// the same grid and curve in z = 0 are: every node stays in the plane, the
// curve is covered in as many sweeps (give or take one), and the nodes sit
// where the z = 0 alignment puts them, carried into the plane, to a
// twentieth of an element (rounding in other coordinates takes other paths).
TEST(Aligner, APlaneMeshInATiltedPlaneIsAlignedAsAPlane) {
  const Mesh flat = triangulated_grid(30, 30, 0, 1, 0, 1);
  const CurveSpec c = circle("c", Vec2(0.5, 0.5), 0.27, 24);
  const PlaneFrame tilt = PlaneFrame::at(Vec3(1, 2, 2) * 0.4, Vec3(1, 2, 2));
  Mesh tilted = flat;
  for (Vec3& p : tilted.nodes) p = tilt.to_space(p.head<2>());
  CurveSpec in_tilt = c;
  in_tilt.plane = {tilt.origin, tilt.n};
  Aligner at0(flat), at1(tilted);
  ASSERT_TRUE(at1.impl().ref.planar);
  ASSERT_TRUE(at1.impl().ref.frame.has_value());
  const Alignment a0 = at0.solve({c}, Start::Cold), a1 = at1.solve({in_tilt}, Start::Cold);
  EXPECT_EQ(a1.report.status, AlignStatus::Aligned) << a1.report.message;
  EXPECT_EQ(a1.report.quality_after.inverted, 0);
  EXPECT_NEAR(a1.report.iterations, a0.report.iterations, 1);
  EXPECT_NEAR(a1.report.quality_after.min, a0.report.quality_after.min, 1e-6);
  EXPECT_EQ(at1.reference().nodes, tilted.nodes);
  double off_plane = 0, apart = 0;
  for (size_t v = 0; v < a0.state.positions.size(); ++v) {
    const Vec3& x = a1.state.positions[v];
    off_plane = std::max(off_plane, std::abs(tilt.n.dot(x - tilt.origin)));
    apart = std::max(apart, (tilt.to_plane(x) - a0.state.positions[v].head<2>()).norm());
  }
  EXPECT_LT(off_plane, 1e-12);
  EXPECT_LT(apart, 0.05 / 30);
}
