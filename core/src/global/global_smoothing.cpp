#include "global/global_smoothing.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "global/coarse_space.hpp"
#include "global/global_objective.hpp"
#include "support/clamped_int.hpp"

namespace ralign {
namespace {

using Eigen::VectorXd;

// The Newton direction d = -H^-1 g at u, by one of Tuning::Global's two
// solvers. Returns false when it has none (a failed factorisation).
class NewtonDirection {
 public:
  explicit NewtonDirection(const Tuning::Global& t) : t_(t) {
    cg_.setTolerance(t.cg_forcing);
    cg_.setMaxIterations(t.cg_max_iterations);
  }

  bool solve(const GlobalObjective& obj, const VectorXd& u, const std::vector<Vec2>& x, double& f,
             VectorXd& g, VectorXd& d) {
    if (t_.cg_forcing > 0) return conjugate_gradients(obj, u, x, f, g, d);
    return cholesky(obj, u, x, f, g, d);
  }
  int cg_iterations() const { return cg_total_; }  // over every step so far
  bool coarse_level() const { return cg_.preconditioner().has_coarse(); }

 private:
  bool conjugate_gradients(const GlobalObjective& obj, const VectorXd& u,
                           const std::vector<Vec2>& x, double& f, VectorXd& g, VectorXd& d) {
    f = obj.hessian(u, x, g, H_, true);
    // The coarse level costs some forty matrix products to build, so it
    // is built only once CG has needed coarse_after iterations in a step
    // (on a band, or a step without long waves, it never is), and then kept:
    // the long waves change little over the rest of the run.
    if (!coarse_built_ && cg_iterations_ >= t_.coarse_after) {
      cg_.preconditioner().set_coarse(coarse_basis(obj, u, x, coarse_cells(obj)), H_);
      coarse_built_ = true;
    }
    cg_.compute(H_);
    d = -cg_.solve(g);
    cg_iterations_ = cg_.iterations();
    cg_total_ += static_cast<int>(cg_iterations_);
    return true;  // a truncated CG still gives a descent direction
  }

  bool cholesky(const GlobalObjective& obj, const VectorXd& u, const std::vector<Vec2>& x,
                double& f, VectorXd& g, VectorXd& d) {
    // The exact Hessian where it is positive definite (near a minimum:
    // quadratic convergence), else each triangle's projected one.
    f = obj.hessian(u, x, g, H_, !t_.exact_hessian);
    if (!analysed_) llt_.analyzePattern(H_);
    analysed_ = true;
    llt_.factorize(H_);
    if (t_.exact_hessian && llt_.info() != Eigen::Success) {
      f = obj.hessian(u, x, g, H_, true);
      llt_.factorize(H_);
    }
    // Rounding can leave a pivot of the (semi-definite, badly scaled)
    // projected Hessian non-positive: shift its diagonal, a little more each try.
    const VectorXd diagonal = H_.diagonal();
    for (double shift = 1e-8; llt_.info() != Eigen::Success && shift < 1; shift *= 100) {
      for (int k = 0; k < H_.rows(); ++k) H_.coeffRef(k, k) = (1 + shift) * diagonal[k] + 1e-300;
      llt_.factorize(H_);
    }
    if (llt_.info() != Eigen::Success) return false;
    d = -llt_.solve(g);
    return true;
  }

  const Tuning::Global& t_;
  Eigen::SparseMatrix<double> H_;
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> llt_;
  bool analysed_ = false;
  // The coarse grid's cells a side: one about coarse_size moving nodes
  // across, at most coarse_cells (0: the diagonal alone).
  int coarse_cells(const GlobalObjective& obj) const {
    if (t_.coarse_cells <= 0) return 0;
    const double side = std::sqrt(static_cast<double>(obj.num_moving())) / t_.coarse_size;
    return clamped_int(side + 0.5, 1, t_.coarse_cells);
  }
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                           TwoLevelPreconditioner>
      cg_;
  bool coarse_built_ = false;       // tried (a failed factorisation is not tried again)
  Eigen::Index cg_iterations_ = 0;  // the last step's
  int cg_total_ = 0;
};

// The step along d from (u, x, f), slope = g . d < 0: backtracking
// (Armijo) from the full step; a full step accepted is then doubled while
// the objective keeps falling, up to `longest` times d (far from the
// minimum the projected Hessian overstates the curvature and a full step
// goes about half the way). Returns the length taken, u, x and f moved
// there; 0 when no length is admissible, nothing moved.
double step_along(const GlobalObjective& obj, const VectorXd& d, double slope, double longest,
                  VectorXd& u, std::vector<Vec2>& x, double& f) {
  VectorXd trial;
  std::vector<Vec2> trial_x;
  const auto value_at = [&](double alpha) {  // at u + alpha d; +infinity when not admissible
    trial = u + alpha * d;
    if (!obj.ordered(trial)) return std::numeric_limits<double>::infinity();
    obj.positions(trial, trial_x);
    return obj.value(trial_x);
  };
  const auto take = [&](double value) {
    u.swap(trial);
    x.swap(trial_x);
    f = value;
  };
  for (double alpha = 1.0; alpha > 1e-12; alpha *= 0.5) {
    const double ft = value_at(alpha);
    if (!(std::isfinite(ft) && ft <= f + 1e-4 * alpha * slope)) continue;
    take(ft);
    if (alpha < 1.0) return alpha;
    double taken = 1.0;
    for (double longer = 2.0; longer <= longest; longer *= 2.0) {
      const double fl = value_at(longer - taken);  // from the point taken
      if (!(std::isfinite(fl) && fl < f)) break;
      take(fl);
      taken = longer;
    }
    return taken;
  }
  return 0.0;
}

// Newton on the objective from u: each step takes NewtonDirection's
// direction and step_along's length. The barrier
// (+infinity at an inverted triangle, or anywhere while untangling's
// delta > 0 keeps it finite) and the curve order test keep every accepted
// point admissible. Stops when a step moves no node more than `tolerance`
// element sizes (Converged), when no descent is left (NoDescent), after
// max_steps (StepLimit) or when `done` says so (untangling: the mesh is
// valid; Converged).
template <class Done>
int newton(const GlobalObjective& obj, NewtonDirection& direction, VectorXd& u,
           std::vector<Vec2>& x, double& f, int max_steps, double tolerance, double longest,
           const StopCheck* stop, GlobalEnd& end, Done done) {
  VectorXd g, d;
  std::vector<Vec2> before;
  end = GlobalEnd::StepLimit;
  int steps = 0;
  for (; steps < max_steps; ++steps) {
    if (done(x)) {
      end = GlobalEnd::Converged;
      break;
    }
    poll_stop(stop, "between global Newton steps");
    if (!direction.solve(obj, u, x, f, g, d)) {
      end = GlobalEnd::NoDescent;
      break;
    }
    const double slope = g.dot(d);
    if (!d.allFinite() || !(slope < 0)) {
      end = GlobalEnd::NoDescent;
      break;
    }
    before = x;
    if (step_along(obj, d, slope, longest, u, x, f) == 0) {
      end = GlobalEnd::NoDescent;
      break;
    }
    if (obj.largest_move(before, x) < tolerance) {
      end = GlobalEnd::Converged;
      ++steps;
      break;
    }
  }
  return steps;
}

}  // namespace

GlobalPhase smooth_globally(const Problem& p, MeshState& s, const std::vector<Attraction>& pulls) {
  return smooth_globally(p, s, p.tuning().global.reach, pulls);
}

GlobalPhase smooth_globally(const Problem& p, MeshState& s, int reach,
                            const std::vector<Attraction>& pulls) {
  GlobalPhase st;
  if (!s.pos3.empty()) return st;  // surfaces: the local phase only
  const Tuning::Global& t = p.tuning().global;
  GlobalObjective obj(p, s, reach, p.options.target == Target::Reference);
  if (obj.size() == 0) return st;
  obj.set_attractions(pulls);
  VectorXd u = obj.start();
  std::vector<Vec2> x;
  obj.positions(u, x);
  st.dofs = obj.size();
  GlobalEnd end = GlobalEnd::NotRun;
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
      NewtonDirection direction(t);  // delta changed: a Hessian of its own
      const int steps =
          newton(obj, direction, u, x, fd, 1, 0.0, t.longest_step, p.stop, end,
                 [&](const std::vector<Vec2>& y) { return obj.min_sigma_ratio(y) > 0; });
      st.cg_iterations += direction.cg_iterations();
      st.newton_steps += steps;
      if (steps == 0) break;  // no descent left
    }
    obj.set_untangling(0);
    if (!(obj.min_sigma_ratio(x) > 0)) {  // still tangled: the state is left as it was
      if (std::getenv("RALIGN_TRACE"))
        std::fprintf(stderr, "global: %d dofs, untangling failed after %d steps (%g -> %g)\n",
                     st.dofs, st.newton_steps, ratio, obj.min_sigma_ratio(x));
      st.end = GlobalEnd::Tangled;
      return st;
    }
  }
  double f = obj.value(x);
  st.energy_before = f;
  NewtonDirection direction(t);
  st.newton_steps += newton(obj, direction, u, x, f, t.max_iterations, t.tolerance, t.longest_step,
                            p.stop, end, [](const std::vector<Vec2>&) { return false; });
  st.cg_iterations += direction.cg_iterations();
  st.coarse_level = direction.coarse_level();
  st.end = end;
  st.energy_after = f;
  obj.write(u, s);
  static const bool trace = std::getenv("RALIGN_TRACE") != nullptr;
  if (trace)
    std::fprintf(stderr,
                 "global: %d dofs, %d steps (%d CG iterations, coarse level %d), energy %.6g -> "
                 "%.6g, %s\n",
                 st.dofs, st.newton_steps, st.cg_iterations, st.coarse_level, st.energy_before,
                 st.energy_after, to_string(st.end));
  return st;
}

}  // namespace ralign
