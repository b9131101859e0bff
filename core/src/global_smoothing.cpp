#include "ralign/global_smoothing.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>

#include "ralign/global_objective.hpp"

namespace ralign {
namespace {

using Eigen::VectorXd;

// Backtracking (Armijo) from alpha = 1 along d; the barrier of the
// objective (+infinity at an inverted triangle) keeps every accepted point
// valid. False when no decrease is found.
bool line_search(const GlobalObjective& obj, VectorXd& u, std::vector<Vec2>& x, double& f,
                 const VectorXd& g, const VectorXd& d, std::vector<Vec2>& trial_x) {
  const double slope = g.dot(d);
  if (!(slope < 0)) return false;
  double alpha = 1.0;
  for (int k = 0; k < 40; ++k, alpha *= 0.5) {
    const VectorXd trial = u + alpha * d;
    obj.positions(trial, trial_x);
    const double ft = obj.value(trial_x);
    if (std::isfinite(ft) && ft <= f + 1e-4 * alpha * slope) {
      u = trial;
      std::swap(x, trial_x);
      f = ft;
      return true;
    }
  }
  return false;
}

}  // namespace

GlobalStats smooth_globally(const Problem& p, MeshState& s) {
  GlobalStats st;
  if (!s.pos3.empty()) return st;  // surfaces: the local phase only
  const Tuning::Global& t = p.tuning().global;
  const GlobalObjective obj(p, s, t.reach, p.options.target == Target::Reference);
  VectorXd u = obj.start();
  std::vector<Vec2> x, trial_x, before;
  obj.positions(u, x);
  double f = obj.value(x);
  if (!std::isfinite(f) || obj.size() == 0) return st;
  st.dofs = obj.size();
  st.energy_before = f;
  VectorXd g, d;
  Eigen::SparseMatrix<double> H;
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>> llt;
  std::deque<std::pair<VectorXd, VectorXd>> memory;  // L-BFGS (s, y)
  VectorXd g_prev, u_prev;
  for (int it = 0; it < t.max_iterations; ++it) {
    if (t.method == 2) {
      obj.gradient(u, x, g);
      if (it > 0) {
        memory.emplace_back(u - u_prev, g - g_prev);
        if (memory.size() > 8) memory.pop_front();
      }
      // Two-loop recursion, H0 = the projected Hessian's diagonal (once).
      if (it == 0) {
        obj.hessian(u, x, g, H);
        d = H.diagonal();
      }
      VectorXd q = g;
      std::vector<double> a(memory.size());
      for (int k = static_cast<int>(memory.size()) - 1; k >= 0; --k) {
        const double rho = 1.0 / memory[k].second.dot(memory[k].first);
        a[k] = rho * memory[k].first.dot(q);
        q -= a[k] * memory[k].second;
      }
      VectorXd r = q.cwiseQuotient(H.diagonal());
      if (!memory.empty()) {
        const auto& [sk, yk] = memory.back();
        const VectorXd hy = yk.cwiseQuotient(H.diagonal());
        r *= sk.dot(yk) / yk.dot(hy);
      }
      for (size_t k = 0; k < memory.size(); ++k) {
        const double rho = 1.0 / memory[k].second.dot(memory[k].first);
        const double b = rho * memory[k].second.dot(r);
        r += (a[k] - b) * memory[k].first;
      }
      d = -r;
      u_prev = u;
      g_prev = g;
    } else {
      f = obj.hessian(u, x, g, H);
      if (t.method == 0) {
        if (it == 0) llt.analyzePattern(H);
        llt.factorize(H);
        d = -llt.solve(g);
      } else {
        Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
        cg.setMaxIterations(50);
        cg.setTolerance(1e-3);
        cg.compute(H);
        d = -cg.solve(g);
      }
    }
    before = x;
    if (!d.allFinite() || !line_search(obj, u, x, f, g, d, trial_x)) {
      if (t.method == 2 && !memory.empty()) {  // restart the memory
        memory.clear();
        continue;
      }
      st.converged = true;  // no descent left
      break;
    }
    st.iterations = it + 1;
    if (obj.largest_move(before, x) < t.tolerance) {
      st.converged = true;
      break;
    }
  }
  st.energy_after = f;
  obj.write(u, s);
  static const bool trace = std::getenv("RALIGN_TRACE") != nullptr;
  if (trace)
    std::fprintf(stderr, "global: %d dofs, %d steps, energy %.6g -> %.6g, converged %d\n", st.dofs,
                 st.iterations, st.energy_before, st.energy_after, st.converged);
  return st;
}

}  // namespace ralign
