#include "metric/local_optimizer.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace ralign {
namespace {

// Newton direction with the Hessian shifted to be safely positive definite.
Vec2 descent_direction(const ObjectiveValue& v) {
  const Mat2& H = v.hessian;
  const double tr = H.trace(), det = H.determinant();
  const double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
  const double lmin = 0.5 * tr - disc, lmax = 0.5 * tr + disc;
  Mat2 M = H;
  const double floor = 1e-8 * std::max(std::abs(lmax), 1e-300);
  if (lmin < floor) M += (floor - lmin) * Mat2::Identity();
  Vec2 d = -M.ldlt().solve(v.gradient);
  if (!d.allFinite() || d.dot(v.gradient) >= 0) d = -v.gradient;
  return d;
}

// Largest sigma-preserving step is not known in closed form; backtracking
// from the full step finds an acceptable one, rejecting inverted positions
// when the local mesh was valid.
bool line_search(const LocalMesh& local, const Vec2& x, const Vec2& d, double f0, double slope,
                 bool keep_valid, int n, double delta, Vec2& x_out, double& f_out) {
  double alpha = 1.0;
  for (int k = 0; k < 30; ++k, alpha *= 0.5) {
    const Vec2 y = x + alpha * d;
    const double f = keep_valid ? objective_value_if_valid(local, y, n, delta)
                                : objective_value(local, y, n, delta);
    if (std::isfinite(f) && f <= f0 + 1e-4 * alpha * slope) {
      x_out = y;
      f_out = f;
      return true;
    }
  }
  return false;
}

double local_size(double scale) { return std::sqrt(std::max(scale, 1e-300)); }

}  // namespace

MoveResult minimize_free(const LocalMesh& local, const Vec2& x0, const MoveSettings& s) {
  if (s.max_iterations <= 0) return {x0, objective_value(local, x0, s.n, 0.0), 0, false};
  const double smin0 = min_sigma(local, x0);
  const double scale = sigma_scale(local, x0);
  const bool was_valid = smin0 > 0.0;
  const double delta = choose_delta(smin0, scale, s.untangle_delta);
  const double tol = s.step_tolerance * local_size(scale);
  Vec2 x = x0;
  double f = 0;
  int it = 0;
  for (; it < s.max_iterations; ++it) {
    const ObjectiveValue v = objective(local, x, s.n, delta);
    if (it == 0) f = v.value;
    if (!std::isfinite(v.value) || !v.gradient.allFinite()) break;
    Vec2 d = descent_direction(v);
    if (d.norm() < tol) break;  // at the minimum already (most nodes far from the curves)
    Vec2 y;
    double fy;
    if (!line_search(local, x, d, f, v.gradient.dot(d), was_valid, s.n, delta, y, fy)) {
      d = -v.gradient;  // fallback: steepest descent
      if (!line_search(local, x, d, f, v.gradient.dot(d), was_valid, s.n, delta, y, fy)) break;
    }
    const double step = (y - x).norm();
    x = y;
    f = fy;
    if (step < tol) break;
  }
  return {x, f, it, !was_valid && min_sigma(local, x) > 0.0};
}

MoveResult minimize_on_line(const LocalMesh& local, const Vec2& x0, const Vec2& direction,
                            double s_lo, double s_hi, const MoveSettings& s) {
  const double smin0 = min_sigma(local, x0);
  const bool was_valid = smin0 > 0.0;
  const double scale = sigma_scale(local, x0);
  const double delta = choose_delta(smin0, scale, s.untangle_delta);
  const double tol = s.step_tolerance * local_size(scale);
  double t = 0, f = objective_value(local, x0, s.n, delta);
  int it = 0;
  for (; it < s.max_iterations; ++it) {
    const Vec2 x = x0 + t * direction;
    const ObjectiveValue v = objective(local, x, s.n, delta);
    if (!std::isfinite(v.value)) break;
    const double g = v.gradient.dot(direction);
    const double h = direction.dot(v.hessian * direction);
    double step = h > 0 ? -g / h : -g;
    bool accepted = false;
    for (int k = 0; k < 30 && !accepted; ++k, step *= 0.5) {
      const double tn = std::clamp(t + step, s_lo, s_hi);
      const Vec2 y = x0 + tn * direction;
      if (was_valid && min_sigma(local, y) <= 0.0) continue;
      const double fy = objective_value(local, y, s.n, delta);
      if (std::isfinite(fy) && fy < f) {
        accepted = std::abs(tn - t) * direction.norm() >= tol;
        t = tn;
        f = fy;
        if (!accepted) break;
      }
    }
    if (!accepted) break;
  }
  const Vec2 x = x0 + t * direction;
  return {x, f, it, !was_valid && min_sigma(local, x) > 0.0};
}

}  // namespace ralign
