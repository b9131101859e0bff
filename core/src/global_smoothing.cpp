#include "ralign/global_smoothing.hpp"

#include <Eigen/SparseCholesky>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "ralign/global_objective.hpp"

namespace ralign {
namespace {

using Eigen::VectorXd;

// Newton on the objective from u: each step solves with the Hessian (the
// exact one if positive definite, else the PSD-projected one) and backtracks (Armijo) from the full
// step. The barrier (+infinity at an inverted triangle, or anywhere while untangling's delta > 0
// keeps it finite) and the curve order test keep every accepted point admissible. Stops when a step
// moves no node more than `tolerance` element sizes, when no descent is left, or when `done` says
// so (untangling: the mesh is valid).
template <class Done>
int newton(const GlobalObjective& obj, VectorXd& u, std::vector<Vec2>& x, double& f, int max_steps,
           double tolerance, bool exact, const StopCheck* stop, bool& converged, Done done) {
  VectorXd g, d;
  Eigen::SparseMatrix<double> H;
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> llt;
  std::vector<Vec2> trial_x, before;
  converged = false;
  int steps = 0;
  for (; steps < max_steps && !done(x); ++steps) {
    poll_stop(stop, "between global Newton steps");
    // The exact Hessian where it is positive definite (near a minimum:
    // quadratic convergence), else each triangle's projected one.
    f = obj.hessian(u, x, g, H, !exact);
    if (steps == 0) llt.analyzePattern(H);
    llt.factorize(H);
    if (exact && llt.info() != Eigen::Success) {
      f = obj.hessian(u, x, g, H, true);
      llt.factorize(H);
    }
    // Rounding can leave a pivot of the (semi-definite, badly scaled)
    // projected Hessian non-positive: shift its diagonal, a little more each try.
    const VectorXd diagonal = H.diagonal();
    for (double shift = 1e-8; llt.info() != Eigen::Success && shift < 1; shift *= 100) {
      for (int k = 0; k < H.rows(); ++k) H.coeffRef(k, k) = (1 + shift) * diagonal[k] + 1e-300;
      llt.factorize(H);
    }
    d = -llt.solve(g);
    const double slope = g.dot(d);
    if (llt.info() != Eigen::Success || !d.allFinite() || !(slope < 0)) {
      converged = true;  // no descent left
      break;
    }
    bool accepted = false;
    for (double alpha = 1.0; alpha > 1e-12 && !accepted; alpha *= 0.5) {
      const VectorXd trial = u + alpha * d;
      if (!obj.ordered(trial)) continue;
      obj.positions(trial, trial_x);
      const double ft = obj.value(trial_x);
      if (std::isfinite(ft) && ft <= f + 1e-4 * alpha * slope) {
        u = trial;
        std::swap(x, trial_x);
        before.swap(trial_x);  // trial_x now holds the previous positions
        f = ft;
        accepted = true;
      }
    }
    if (!accepted) {
      converged = true;
      break;
    }
    if (obj.largest_move(before, x) < tolerance) {
      converged = true;
      ++steps;
      break;
    }
  }
  return steps;
}

}  // namespace

GlobalStats smooth_globally(const Problem& p, MeshState& s, const std::vector<Attraction>& pulls) {
  return smooth_globally(p, s, p.tuning().global.reach, pulls);
}

GlobalStats smooth_globally(const Problem& p, MeshState& s, int reach,
                            const std::vector<Attraction>& pulls) {
  GlobalStats st;
  if (!s.pos3.empty()) return st;  // surfaces: the local phase only
  const Tuning::Global& t = p.tuning().global;
  GlobalObjective obj(p, s, reach, p.options.target == Target::Reference);
  if (obj.size() == 0) return st;
  obj.set_attractions(pulls);
  VectorXd u = obj.start();
  std::vector<Vec2> x;
  obj.positions(u, x);
  st.dofs = obj.size();
  bool converged = false;
  // A tangled start is untangled first: h(sigma) with delta from the most
  // inverted triangle (the rule of the paper's ref. [9], mesh-wide, after
  // each step), until no triangle is inverted.
  const double ratio = obj.min_sigma_ratio(x);
  if (!(ratio > 0)) {
    const double e = t.untangle;
    double last = ratio;
    for (int k = 0; k < t.max_iterations; ++k) {
      const double r = obj.min_sigma_ratio(x);
      if (r > 0) break;
      if (k % 4 == 3) {  // stuck: no progress in the last four steps
        if (!(r > last + 0.01 * std::abs(last))) break;
        last = r;
      }
      obj.set_untangling(std::sqrt(e * (e - r)));
      double fd = obj.value(x);
      const int steps =
          newton(obj, u, x, fd, 1, 0.0, t.exact_hessian, p.stop, converged,
                 [&](const std::vector<Vec2>& y) { return obj.min_sigma_ratio(y) > 0; });
      st.iterations += steps;
      if (steps == 0) break;  // no descent left
    }
    obj.set_untangling(0);
    if (!(obj.min_sigma_ratio(x) > 0)) {  // still tangled: the state is left as it was
      if (std::getenv("RALIGN_TRACE"))
        std::fprintf(stderr, "global: %d dofs, untangling failed after %d steps (%g -> %g)\n",
                     st.dofs, st.iterations, ratio, obj.min_sigma_ratio(x));
      return GlobalStats{};
    }
  }
  double f = obj.value(x);
  st.energy_before = f;
  st.iterations += newton(obj, u, x, f, t.max_iterations, t.tolerance, t.exact_hessian, p.stop,
                          converged, [](const std::vector<Vec2>&) { return false; });
  st.converged = converged;
  st.energy_after = f;
  obj.write(u, s);
  static const bool trace = std::getenv("RALIGN_TRACE") != nullptr;
  if (trace)
    std::fprintf(stderr, "global: %d dofs, %d steps, energy %.6g -> %.6g, converged %d\n", st.dofs,
                 st.iterations, st.energy_before, st.energy_after, st.converged);
  return st;
}

}  // namespace ralign
