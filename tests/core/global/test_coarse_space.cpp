// The global phase's linear algebra: the projected Hessian stays positive
// semi-definite where curve nodes slide (CG's direction is downhill only
// then), and the coarse level of CG's preconditioner reaches the long waves.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/IterativeLinearSolvers>
#include <algorithm>

#include "global/coarse_space.hpp"
#include "global/global_objective.hpp"
#include "global/global_smoothing.hpp"
#include "hand_run.hpp"
#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/quality.hpp"

using namespace ralign;
using test::HandRun;

namespace {

const CurveSpec kCircle = test::circle("c", Vec2(0.5, 0.5), 0.25, 24);

// A state whose on-curve nodes sit on a circle moved by `shift` from the
// one they were aligned to, as a warm step starts: large gradients along
// the curve.
AlignOptions sliding() {
  AlignOptions o;
  o.slide_boundary = true;
  return o;
}

HandRun moved_circle_run(int cells, double shift, const AlignOptions& o = sliding()) {
  Aligner aligner(triangulated_grid(cells, cells, 0, 1, 0, 1), o);
  EXPECT_EQ(aligner.align({kCircle}).status, AlignStatus::Aligned);
  const CurveSpec moved = test::circle("c", Vec2(0.5 + shift, 0.5 - 0.5 * shift), 0.25, 24);
  return HandRun(triangulated_grid(cells, cells, 0, 1, 0, 1), {moved}, o, &aligner.state());
}

// The global objective of a run at its start, and its projected Hessian.
struct AtStart {
  explicit AtStart(HandRun& run) : obj(run.problem, run.state, -1, false), u(obj.start()) {
    obj.positions(u, x);
    energy = obj.hessian(u, x, g, H, true);
  }
  GlobalObjective obj;
  Eigen::VectorXd u, g;
  std::vector<Vec2> x;
  Eigen::SparseMatrix<double> H;
  double energy;
};

}  // namespace

TEST(GlobalHessian, ProjectedIsPositiveSemiDefiniteWithSlidingCurveNodes) {
  for (const double shift : {0.01, 0.03, 0.05}) {
    HandRun run = moved_circle_run(12, shift);
    const AtStart a(run);
    int curve_nodes = 0;
    for (int i = 0; i < a.obj.num_moving(); ++i)
      curve_nodes += a.obj.kind(i) == GlobalObjective::Kind::Curve;
    ASSERT_GT(curve_nodes, 8);
    ASSERT_TRUE(std::isfinite(a.energy)) << "shift " << shift;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(Eigen::MatrixXd(a.H), false);
    const Eigen::VectorXd lambda = eig.eigenvalues();
    EXPECT_GE(lambda.minCoeff(), -1e-10 * lambda.cwiseAbs().maxCoeff()) << "shift " << shift;
  }
}

TEST(CoarseSpace, BasisInterpolatesAUniformFieldThroughEachNodesPath) {
  HandRun run = moved_circle_run(12, 0.0);
  const AtStart a(run);
  const GlobalObjective& obj = a.obj;
  const Eigen::VectorXd& u = a.u;
  const std::vector<Vec2>& x = a.x;
  const int cells = 3;
  const Eigen::SparseMatrix<double> P = coarse_basis(obj, u, x, cells);
  ASSERT_EQ(P.rows(), obj.size());
  ASSERT_EQ(P.cols(), 2 * (cells + 1) * (cells + 1));
  // The field (a, b) at every coarse vertex: bilinear weights sum to one,
  // so a free node gets (a, b) and a sliding node its path's component.
  const Vec2 field(0.3, -0.7);
  Eigen::VectorXd c(P.cols());
  for (Eigen::Index k = 0; k < c.size(); k += 2) c.segment<2>(k) = field;
  const Eigen::VectorXd du = P * c;
  int sliding = 0;
  for (int i = 0; i < obj.num_moving(); ++i) {
    const Mat2 J = obj.jacobian(i, u);
    if (obj.kind(i) == GlobalObjective::Kind::Free) {
      EXPECT_NEAR(du[obj.dof(i)], field.x(), 1e-12);
      EXPECT_NEAR(du[obj.dof(i) + 1], field.y(), 1e-12);
    } else {
      EXPECT_NEAR(du[obj.dof(i)], J.col(0).dot(field), 1e-12);
      ++sliding;
    }
  }
  EXPECT_GT(sliding, 8);  // curve nodes and boundary nodes
}

TEST(CoarseSpace, CutsConjugateGradientIterationsForTheSameSolution) {
  HandRun run = moved_circle_run(32, 0.02);
  const AtStart a(run);
  const Eigen::SparseMatrix<double>& H = a.H;
  const Eigen::VectorXd& g = a.g;

  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> diagonal;
  diagonal.setTolerance(1e-8);
  diagonal.setMaxIterations(5000);
  diagonal.compute(H);
  const Eigen::VectorXd d_diagonal = diagonal.solve(g);

  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                           TwoLevelPreconditioner>
      two_level;
  two_level.setTolerance(1e-8);
  two_level.setMaxIterations(5000);
  two_level.preconditioner().set_coarse(coarse_basis(a.obj, a.u, a.x, 8), H);
  ASSERT_TRUE(two_level.preconditioner().has_coarse());
  two_level.compute(H);
  const Eigen::VectorXd d_two_level = two_level.solve(g);

  ASSERT_EQ(diagonal.info(), Eigen::Success);
  ASSERT_EQ(two_level.info(), Eigen::Success);
  EXPECT_LT(two_level.iterations(), diagonal.iterations() / 2)
      << two_level.iterations() << " against " << diagonal.iterations();
  EXPECT_LT((d_two_level - d_diagonal).norm(), 1e-5 * d_diagonal.norm());
}

TEST(CoarseSpace, NoCellsLeavesTheDiagonalAlone) {
  HandRun run = moved_circle_run(8, 0.0);
  const AtStart a(run);
  TwoLevelPreconditioner m;
  m.set_coarse(coarse_basis(a.obj, a.u, a.x, 0), a.H);
  EXPECT_FALSE(m.has_coarse());
  m.compute(a.H);
  const Eigen::VectorXd z = m.solve(a.g);
  for (Eigen::Index k = 0; k < a.g.size(); ++k) EXPECT_DOUBLE_EQ(z[k], a.g[k] / a.H.coeff(k, k));
}

// The global phase builds the coarse level once a step's CG needed
// coarse_after iterations, and then needs fewer iterations for the same
// minimum.
TEST(CoarseSpace, TheGlobalPhaseBuildsItWhereCGNeedsIt) {
  struct Run {
    GlobalPhase stats;
    double worst;
  };
  auto run_with = [](int coarse_cells, int coarse_after) {
    AlignOptions o = sliding();
    o.tuning.global.coarse_cells = coarse_cells;
    o.tuning.global.coarse_after = coarse_after;
    HandRun run = moved_circle_run(24, 0.03, o);
    const GlobalPhase st = smooth_globally(run.problem, run.state);
    double worst = 1;
    for (const auto& t : run.ref.mesh.triangles)
      worst = std::min(worst, mean_ratio(run.pos(t[0]), run.pos(t[1]), run.pos(t[2])));
    return Run{st, worst};
  };
  const Run diagonal = run_with(0, 10);
  const Run standard = run_with(12, 10);
  const Run never = run_with(12, 1 << 30);
  for (const Run* r : {&diagonal, &standard, &never})
    ASSERT_EQ(r->stats.end, GlobalEnd::Converged) << to_string(r->stats.end);
  EXPECT_FALSE(diagonal.stats.coarse_level);
  EXPECT_FALSE(never.stats.coarse_level);
  EXPECT_EQ(never.stats.cg_iterations, diagonal.stats.cg_iterations);
  EXPECT_TRUE(standard.stats.coarse_level);
  EXPECT_LT(standard.stats.cg_iterations, diagonal.stats.cg_iterations)
      << standard.stats.cg_iterations << " against " << diagonal.stats.cg_iterations;
  EXPECT_NEAR(standard.stats.energy_after, diagonal.stats.energy_after,
              1e-6 * diagonal.stats.energy_after);
  EXPECT_NEAR(standard.worst, diagonal.worst, 1e-3);
  EXPECT_GT(standard.worst, 0.3);
}
