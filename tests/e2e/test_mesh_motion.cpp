// The mesh-motion options (AlignOptions::smoothing, target, chain) on the
// cases of the FSI issue, and the motion figures every step reports:
//   - the global phase never inverts and raises the minimum on TMOP's
//     circle case (64 x 64 grid, circle r = 0.25 through 24 points); with
//     the boundary sliding it passes TMOP's mean;
//   - reference chains pass TMOP's fixed-boundary minimum, and under the
//     global phase its sliding mean; with n = 4 its sliding minimum too;
//   - reference chains give back the same mesh after a periodic motion,
//     and their nodes do not hop across a body;
//   - reference targets keep a graded mesh's grading, ideal ones do not;
//   - largest node move, largest curve move and their ratio are those of
//     the states;
//   - the Turek-Hron flag aligns under all of them (chain=reference hands
//     curves that meet the boundary to projecting/smoothing);
//   - the global phase answers the caller's StopCheck;
//   - the free nodes' speed limit holds them to the curves' speed;
//   - a relaxed reference (relax_reference) is the grid at its own minimum,
//     and from it n = 2 passes TMOP's sliding minimum and mean.
// Figures (and the targets not met) are bench/fsi_targets.cpp's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "e2e_support.hpp"
#include "global/relaxed_reference.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/io/mesh_io.hpp"
#include "ralign/quality.hpp"
#include "step/aligner_impl.hpp"

namespace ralign::e2e {
namespace {

AlignOptions with(Smoothing smoothing, Target target, Chain chain) {
  AlignOptions o;
  o.smoothing = smoothing;
  o.target = target;
  o.chain = chain;
  return o;
}

double largest_move(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double m = 0;
  for (size_t v = 0; v < a.size(); ++v) m = std::max(m, (a[v] - b[v]).norm());
  return m;
}

TEST(MeshMotion, GlobalPhaseRaisesTheMinimumOnTheTmopCircleAndNeverInverts) {
  const Mesh grid = triangulated_grid(64, 64, 0, 1, 0, 1);
  const std::vector<CurveSpec> curves = {circle("circle", {0.5, 0.5}, 0.25, 24, 0.0)};
  const Figures local = align_and_check("tmop circle, local", grid, curves);
  const Figures global = align_and_check("tmop circle, global", grid, curves,
                                         with(Smoothing::Global, Target::Ideal, Chain::Projected));
  EXPECT_GT(global.min_quality, local.min_quality);

  // Sliding boundary: the whole mesh shears towards equilateral triangles.
  AlignOptions sliding = with(Smoothing::Global, Target::Ideal, Chain::Projected);
  sliding.slide_boundary = true;
  Aligner aligner(grid, sliding);
  const AlignReport r = aligner.align(curves);
  ASSERT_EQ(r.status, AlignStatus::Aligned) << r.message;
  for (const CurveReport& c : r.curves) EXPECT_EQ(c.coverage, 1.0);
  EXPECT_EQ(summarize_quality(aligner.current_mesh()).inverted, 0);  // recounted
  EXPECT_GE(r.quality_after.mean, 0.976);                            // TMOP's best mean
}

// Reference chains take the grid's long edges where the circle runs along
// its diagonals (projection takes a staircase there): with the boundary
// fixed they pass TMOP's minimum (0.603); with smoothing = global the whole
// mesh moves under them (not only their band), so sliding passes TMOP's
// mean as well.
TEST(MeshMotion, ReferenceChainsPassTmopsFixedBoundaryMinimum) {
  const Mesh grid = triangulated_grid(64, 64, 0, 1, 0, 1);
  const std::vector<CurveSpec> curves = {circle("circle", {0.5, 0.5}, 0.25, 24, 0.0)};
  AlignOptions fixed = with(Smoothing::Local, Target::Ideal, Chain::Reference);
  fixed.n = 2;
  const Figures f = align_and_check("tmop circle, reference chains", grid, curves, fixed);
  EXPECT_GE(f.min_quality, 0.603);

  AlignOptions sliding = with(Smoothing::Global, Target::Ideal, Chain::Reference);
  sliding.n = 2;
  sliding.slide_boundary = true;
  Aligner aligner(grid, sliding);
  const AlignReport r = aligner.align(curves);
  ASSERT_EQ(r.status, AlignStatus::Aligned) << r.message;
  for (const CurveReport& c : r.curves) EXPECT_EQ(c.coverage, 1.0);
  EXPECT_EQ(summarize_quality(aligner.current_mesh()).inverted, 0);
  EXPECT_GE(r.quality_after.mean, 0.976);
  EXPECT_GT(r.quality_after.min, f.min_quality);  // the whole mesh helps the minimum too
}

// n = 4 (|K'eta|_4: the worst triangles weigh more than under the paper's
// n = 1 or 2) with the boundary sliding: TMOP's best minimum (0.712, its
// shape metric 58) and its best mean (0.976) together.
TEST(MeshMotion, ExponentFourPassesTmopsSlidingMinimumAndMean) {
  const Mesh grid = triangulated_grid(64, 64, 0, 1, 0, 1);
  AlignOptions o = with(Smoothing::Global, Target::Ideal, Chain::Reference);
  o.n = 4;
  o.slide_boundary = true;
  Aligner aligner(grid, o);
  const AlignReport r = aligner.align({circle("circle", {0.5, 0.5}, 0.25, 24, 0.0)});
  ASSERT_EQ(r.status, AlignStatus::Aligned) << r.message;
  for (const CurveReport& c : r.curves) EXPECT_EQ(c.coverage, 1.0);
  const QualitySummary q = summarize_quality(aligner.current_mesh());
  EXPECT_EQ(q.inverted, 0);
  EXPECT_GE(q.min, 0.712);
  EXPECT_GE(q.mean, 0.976);
}

// relax_reference: the grid is relaxed once, the session's reference and
// first state stay the grid, and the solve from the relaxed grid passes
// TMOP's sliding minimum and mean with the paper's n = 2 (the plain grid
// needs n = 4 for the minimum), a warm step and a reset included.
TEST(MeshMotion, ARelaxedReferencePassesTmopsSlidingFiguresWithNTwo) {
  const Mesh grid = triangulated_grid(64, 64, 0, 1, 0, 1);
  AlignOptions o = with(Smoothing::Global, Target::Ideal, Chain::Projected);
  o.n = 2;
  o.slide_boundary = true;
  o.relax_reference = true;
  Aligner aligner(grid, o);
  EXPECT_EQ(aligner.reference().nodes, grid.nodes);
  EXPECT_EQ(aligner.state().positions, grid.nodes);  // relaxing commits nothing
  const auto circle_at = [](double x) { return circle("circle", {x, 0.5}, 0.25, 24, 0.0); };
  for (const double x : {0.5, 0.51}) {
    const AlignReport r =
        x == 0.5 ? aligner.align({circle_at(x)}) : aligner.advance({circle_at(x)});
    ASSERT_EQ(r.status, AlignStatus::Aligned) << r.message;
    for (const CurveReport& c : r.curves) EXPECT_EQ(c.coverage, 1.0);
    const QualitySummary q = summarize_quality(aligner.current_mesh());
    EXPECT_EQ(q.inverted, 0) << x;
    EXPECT_GE(q.min, 0.712) << x;
    EXPECT_GE(q.mean, 0.99) << x;  // the plain grid's: 0.978
  }
  aligner.reset();
  EXPECT_EQ(aligner.state().positions, grid.nodes);
  // The same without relaxing: the minimum stays below TMOP's.
  o.relax_reference = false;
  Aligner plain(grid, o);
  ASSERT_EQ(plain.align({circle_at(0.5)}).status, AlignStatus::Aligned);
  EXPECT_LT(summarize_quality(plain.current_mesh()).mean, 0.99);
}

// What relaxing is: the grid at the objective's minimum without curves
// (every triangle nearer the ideal one, none inverted, the boundary nodes
// on the boundary), and nothing to do for a reference target.
TEST(MeshMotion, RelaxingMovesTheGridToItsOwnMinimumOnly) {
  const Mesh grid = triangulated_grid(24, 24, 0, 1, 0, 1);
  AlignOptions o;
  o.slide_boundary = true;
  o.relax_reference = true;
  const ReferenceMesh ref(grid, o.tuning);
  const std::optional<Mesh> relaxed = relaxed_mesh(ref, o);
  ASSERT_TRUE(relaxed.has_value());
  EXPECT_EQ(relaxed->triangles, grid.triangles);
  const QualitySummary before = summarize_quality(grid), after = summarize_quality(*relaxed);
  EXPECT_EQ(after.inverted, 0);
  EXPECT_GT(after.mean, before.mean + 0.1);  // 0.866 for right triangles
  for (int v = 0; v < grid.num_nodes(); ++v) {
    const Vec3& p = relaxed->nodes[v];
    EXPECT_TRUE(p.x() >= 0 && p.x() <= 1 && p.y() >= 0 && p.y() <= 1) << v;
    if (ref.topo.is_boundary_node[v])  // on the square's sides still
      EXPECT_TRUE(std::min({p.x(), 1 - p.x(), p.y(), 1 - p.y()}) < 1e-12) << v;
  }
  o.target = Target::Reference;
  EXPECT_FALSE(relaxed_mesh(ref, o).has_value());
  o.target = Target::Ideal;
  o.relax_reference = false;
  EXPECT_FALSE(relaxed_mesh(ref, o).has_value());
}

// A circle moved out and back again: the mesh at the end is the one at the
// start (warm steps all the way), to within the global phase's tolerance.
TEST(MeshMotion, ReferenceChainsGiveBackTheSameMeshAfterACycle) {
  const Mesh grid = triangulated_grid(32, 32, 0, 1, 0, 1);
  const double h = 1.0 / 32;
  const auto at = [](int k) {
    return std::vector<CurveSpec>{circle("c", {0.45 + 0.012 * k, 0.5}, 0.2, 24, 0.0)};
  };
  Aligner aligner(grid, with(Smoothing::Local, Target::Ideal, Chain::Reference));
  ASSERT_EQ(aligner.align(at(0)).status, AlignStatus::Aligned);
  const std::vector<Vec3> start = aligner.state().positions;
  double moved = 0;
  for (int k : {1, 2, 3, 4, 5, 6, 5, 4, 3, 2, 1, 0}) {
    const AlignReport r = aligner.advance(at(k));
    ASSERT_EQ(r.status, AlignStatus::Aligned) << "step to " << k << ": " << r.message;
    EXPECT_EQ(r.quality_after.inverted, 0);
    moved = std::max(moved, largest_move(start, aligner.state().positions));
  }
  EXPECT_GT(moved, h);  // the mesh did move on the way (the circle: 0.072)
  // Within the tolerance (5e-3 h; measured: 2.4e-3 h).
  EXPECT_LT(largest_move(start, aligner.state().positions),
            AlignOptions().tuning.global.tolerance * h);
  expect_aligned("reference chains after the cycle", grid, aligner, aligner.advance(at(0)));
}

// Arc length, along the polygon of c's points, from point 0 to curve key k.
double arc_at(const CurveSpec& c, double k) {
  const int n = static_cast<int>(c.points.size());
  double arc = 0;
  for (int i = 0; i < n; ++i) {
    const double chord = (c.points[(i + 1) % n] - c.points[i]).norm();
    if (k < i + 1) return arc + (k - i) * chord;
    arc += chord;
  }
  return arc;
}

// Reference chains price a node near the middle of a body: as the pitching
// profile sweeps over it, such a node leaves one side's chain and later
// joins the other's, rather than hopping across the profile in one step by
// its thickness there. Only near the trailing edge, where the profile is
// thinner than an element, does a node go from one side to the other (round
// the edge, more than 0.05 of arc), and it moves less than 0.024 there (the
// grid is 0.025; without the price up to 0.033, at 0.84 chord).
TEST(MeshMotion, ReferenceChainNodesDoNotHopAcrossTheProfile) {
  Aligner aligner(naca0012_grid(), with(Smoothing::Local, Target::Ideal, Chain::Reference));
  ASSERT_EQ(aligner.align({naca0012_curve(0, true)}).status, AlignStatus::Aligned);
  double worst = 0;
  int across = 0;
  for (int deg = 1; deg <= 30; ++deg) {
    const CurveSpec profile = naca0012_curve(deg, true);
    const AlignmentState before = aligner.state();
    const AlignReport r = aligner.advance({profile});
    ASSERT_EQ(r.status, AlignStatus::Aligned) << deg << " degrees: " << r.message;
    EXPECT_EQ(r.quality_after.inverted, 0);
    const AlignmentState& after = aligner.state();
    const double length = arc_at(profile, static_cast<double>(profile.points.size()));
    for (size_t v = 0; v < after.place.size(); ++v) {
      if (before.place[v].curve != 0 || after.place[v].curve != 0) continue;
      const CurvePlace &a = before.place[v], &b = after.place[v];
      const double d =
          std::abs(arc_at(profile, a.segment + a.t) - arc_at(profile, b.segment + b.t));
      if (std::min(d, length - d) < 0.05) continue;  // along its own side
      ++across;
      worst = std::max(worst, (after.positions[v] - before.positions[v]).norm());
    }
  }
  std::printf(
      "[ figures  ] pitching, reference chains: %d nodes across the profile, largest move %.4f\n",
      across, worst);
  EXPECT_GT(across, 0);  // the trailing edge is thinner than an element
  EXPECT_LT(worst, 0.024);
}

// Mean |log(area / reference area)| over the triangles whose centroid is
// farther than `away` from the circle (centre c, radius r).
double grading_change(const Mesh& ref, const Mesh& now, const Vec2& c, double r, double away) {
  const auto area = [](const Mesh& m, const Triangle& t) {
    const Vec2 a = m.xy(t[0]), b = m.xy(t[1]), d = m.xy(t[2]);
    return 0.5 * ((b - a).x() * (d - a).y() - (b - a).y() * (d - a).x());
  };
  double sum = 0;
  int count = 0;
  for (const Triangle& t : ref.triangles) {
    const Vec2 g = (ref.xy(t[0]) + ref.xy(t[1]) + ref.xy(t[2])) / 3;
    if (std::abs((g - c).norm() - r) <= away) continue;
    sum += std::abs(std::log(area(now, t) / area(ref, t)));
    ++count;
  }
  return sum / count;
}

TEST(MeshMotion, ReferenceTargetsKeepAGradedMeshsGrading) {
  const Mesh channel = graded_channel();
  double change[2] = {0, 0};
  for (const Target target : {Target::Ideal, Target::Reference}) {
    Aligner aligner(channel, with(Smoothing::Local, target, Chain::Projected));
    for (int k = 0; k <= 5; ++k) {
      const Vec2 c(0.9 + 0.02 * k, 0.4);
      const std::vector<CurveSpec> curves = {circle("c", c, 0.12, 24, 0.0)};
      const AlignReport r = k == 0 ? aligner.align(curves) : aligner.advance(curves);
      expect_aligned(target == Target::Ideal ? "graded, ideal" : "graded, reference", channel,
                     aligner, r);
      double& worst = change[target == Target::Reference];
      worst = std::max(worst, grading_change(channel, aligner.current_mesh(), c, 0.12, 0.15));
    }
  }
  std::printf("[ figures  ] graded channel: mean |log area ratio| ideal %.4f, reference %.4f\n",
              change[0], change[1]);
  EXPECT_GT(change[0], 0.1);   // the ideal target equalises the rows
  EXPECT_LT(change[1], 0.02);  // the reference target keeps them
}

// The figures are those of the states: the largest move of a node between
// the committed state and the step's, of a curve point, and their ratio.
TEST(MeshMotion, EveryStepReportsItsMotion) {
  const Mesh grid = triangulated_grid(24, 24, 0, 1, 0, 1);
  for (const Chain chain : {Chain::Projected, Chain::Reference}) {
    Aligner aligner(grid, with(Smoothing::Local, Target::Ideal, chain));
    ASSERT_EQ(aligner.align({circle("c", {0.5, 0.5}, 0.25, 24, 0.0)}).status, AlignStatus::Aligned);
    const std::vector<Vec3> before = aligner.state().positions;
    const AlignReport r = aligner.advance({circle("c", {0.52, 0.5}, 0.25, 24, 0.0)});
    ASSERT_EQ(r.status, AlignStatus::Aligned) << r.message;
    EXPECT_NEAR(r.largest_curve_move, 0.02, 1e-12);
    EXPECT_NEAR(r.largest_node_move, largest_move(before, aligner.state().positions), 1e-12);
    EXPECT_GT(r.largest_node_move, 0.0);
    EXPECT_NEAR(r.motion_ratio, r.largest_node_move / r.largest_curve_move, 1e-9);
  }
}

// Nodes free after a step (free before, or released by a curve) that moved farther than
// `limit` times the step's largest curve move, over the pitching profile's
// first 20 degrees.
int free_nodes_over(double limit, const AlignOptions& o) {
  Aligner aligner(naca0012_grid(), o);
  EXPECT_EQ(aligner.align({naca0012_curve(0, true)}).status, AlignStatus::Aligned);
  int over = 0;
  for (int deg = 1; deg <= 20; ++deg) {
    const AlignmentState before = aligner.state();
    const AlignReport r = aligner.advance({naca0012_curve(deg, true)});
    EXPECT_EQ(r.status, AlignStatus::Aligned) << deg << " degrees: " << r.message;
    EXPECT_EQ(r.quality_after.inverted, 0);
    if (r.fell_back_to_cold) continue;  // a cold solve starts afresh
    const AlignmentState& after = aligner.state();
    for (size_t v = 0; v < after.positions.size(); ++v)
      over += after.role[v] == NodeRole::Free &&
              (after.positions[v] - before.positions[v]).norm() > limit * r.largest_curve_move;
  }
  return over;
}

// Tuning::Warm::speed_limit: free nodes move at most that multiple of the
// curves' largest move in a warm step, wherever their triangles allow it.
TEST(MeshMotion, TheSpeedLimitHoldsFreeNodesToTheCurvesSpeed) {
  AlignOptions limited;
  limited.tuning.warm.speed_limit = 1.5;
  const int free_over = free_nodes_over(1.5, AlignOptions{});
  const int limited_over = free_nodes_over(1.5 * (1 + 1e-9), limited);
  EXPECT_GT(free_over, 0);
  EXPECT_LT(limited_over, free_over / 4) << free_over;
}

// The Turek-Hron flag (its curve meets the cylinder's wall) under every
// mesh-motion option: chain=reference hands it to projecting/smoothing, and
// every step aligns, untangled, as with the defaults.
TEST(MeshMotion, TheTurekHronFlagAlignsUnderEveryOption) {
  const Mesh mesh =
      io::read_mesh(std::string(RALIGN_SOURCE_DIR) + "/examples/meshes/turek_hron.msh").mesh;
  Aligner aligner(mesh, with(Smoothing::Global, Target::Reference, Chain::Reference));
  for (int k = 0; k <= 5; ++k) {  // the tip swinging out to 0.057
    const std::vector<CurveSpec> flag = {turek_hron_flag(turek_hron_deflection(k))};
    const AlignReport r = k == 0 ? aligner.align(flag) : aligner.advance(flag);
    ASSERT_EQ(r.status, AlignStatus::Aligned) << "step " << k << ": " << r.message;
    for (const CurveReport& c : r.curves) EXPECT_EQ(c.coverage, 1.0) << k;
    EXPECT_EQ(summarize_quality(aligner.current_mesh()).inverted, 0) << k;
    EXPECT_GE(r.quality_after.min, 0.3) << k;
  }
}

// The global phase polls the caller's StopCheck between its Newton steps:
// stopping one poll after the last one a local run makes cancels it there.
TEST(MeshMotion, TheGlobalPhaseCanBeCancelled) {
  const Mesh grid = triangulated_grid(32, 32, 0, 1, 0, 1);
  const std::vector<CurveSpec> curves = {circle("c", {0.5, 0.5}, 0.25, 24, 0.0)};
  int polls = 0;
  const StopCheck count = [&] { return ++polls, false; };
  Aligner local(grid);
  ASSERT_EQ(local.solve(curves, Start::Cold, count).report.status, AlignStatus::Aligned);
  const int local_polls = polls;
  Aligner global(grid, with(Smoothing::Global, Target::Ideal, Chain::Projected));
  polls = 0;
  const StopCheck late = [&] { return ++polls > local_polls; };
  EXPECT_THROW(global.solve(curves, Start::Cold, late), Cancelled);
}

// The report says what the global phase did: nothing under local smoothing;
// converged, with its work and a lower energy, under global; and a step
// limit reached first is neither called converged nor kept quiet.
TEST(MeshMotion, TheReportSaysHowTheGlobalPhaseEnded) {
  const Mesh grid = triangulated_grid(32, 32, 0, 1, 0, 1);
  const std::vector<CurveSpec> curves = {circle("c", {0.5, 0.5}, 0.25, 24, 0.0)};
  const AlignReport local = Aligner(grid).solve(curves, Start::Cold).report;
  EXPECT_EQ(local.global.end, GlobalEnd::NotRun);
  EXPECT_EQ(local.global.newton_steps, 0);

  AlignOptions o = with(Smoothing::Global, Target::Ideal, Chain::Projected);
  o.slide_boundary = true;  // the shear: several Newton steps
  const AlignReport global = Aligner(grid, o).solve(curves, Start::Cold).report;
  ASSERT_EQ(global.status, AlignStatus::Aligned) << global.message;
  EXPECT_EQ(global.global.end, GlobalEnd::Converged) << to_string(global.global.end);
  EXPECT_GT(global.global.dofs, 1500);  // the whole grid: 31 x 31 free nodes, 4 x 31 sliding
  EXPECT_GE(global.global.newton_steps, 3);
  EXPECT_GT(global.global.cg_iterations, 0);
  EXPECT_LT(global.global.energy_after, global.global.energy_before);
  EXPECT_EQ(global.message.find("Newton"), std::string::npos) << global.message;

  o.tuning.global.max_iterations = 1;
  const AlignReport cut = Aligner(grid, o).solve(curves, Start::Cold).report;
  EXPECT_EQ(cut.global.end, GlobalEnd::StepLimit);
  EXPECT_EQ(cut.global.newton_steps, 1);
  EXPECT_NE(cut.message.find("not converged"), std::string::npos) << cut.message;

  // Reference chains smooth their band with the global phase, local smoothing or not.
  const AlignReport chains = Aligner(grid, with(Smoothing::Local, Target::Ideal, Chain::Reference))
                                 .solve(curves, Start::Cold)
                                 .report;
  ASSERT_EQ(chains.status, AlignStatus::Aligned) << chains.message;
  EXPECT_EQ(chains.global.end, GlobalEnd::Converged) << to_string(chains.global.end);
  EXPECT_GT(chains.global.dofs, 0);
  EXPECT_LT(chains.global.dofs, global.global.dofs);  // a band of rings, not the whole grid
}

}  // namespace
}  // namespace ralign::e2e
