#include "metric/tet_local_optimizer.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace ralign {
namespace {

// -M^-1 g with M the Hessian shifted to be safely positive definite
// (smallest eigenvalue at least 1e-8 of the largest); -g when that fails to
// descend.
template <int N>
Eigen::Matrix<double, N, 1> shifted_newton(const Eigen::Matrix<double, N, N>& H,
                                           const Eigen::Matrix<double, N, 1>& g) {
  using Mat = Eigen::Matrix<double, N, N>;
  Eigen::SelfAdjointEigenSolver<Mat> eig;
  eig.computeDirect(H, Eigen::EigenvaluesOnly);
  const double lmin = eig.eigenvalues().minCoeff(), lmax = eig.eigenvalues().maxCoeff();
  const double floor = 1e-8 * std::max(std::abs(lmax), 1e-300);
  Mat M = H;
  if (!(lmin >= floor)) M += (floor - (std::isfinite(lmin) ? lmin : 0.0)) * Mat::Identity();
  Eigen::Matrix<double, N, 1> d = -M.ldlt().solve(g);
  if (!d.allFinite() || d.dot(g) >= 0) d = -g;
  return d;
}

double local_size(double scale) { return std::cbrt(std::max(scale, 1e-300)); }

// The objective, +infinity where a valid star would become invalid.
double value_at(const TetLocalMesh& local, const Vec3& x, bool keep_valid, int n, double delta) {
  return keep_valid ? objective_value_if_valid(local, x, n, delta)
                    : objective_value(local, x, n, delta);
}

// The star's starting state: validity, the sigma scale and the delta of
// choose_delta, and the step tolerance in space.
struct Start {
  bool valid;
  double delta, tol;
};

Start start_at(const TetLocalMesh& local, const Vec3& x0, const MoveSettings& s) {
  const double smin = min_sigma(local, x0), scale = sigma_scale(local, x0);
  return {smin > 0.0, choose_delta(smin, scale, s.untangle_delta),
          s.step_tolerance * local_size(scale)};
}

// Armijo backtracking from the full step along d in the parameters p of a
// position map (identity, surface or curve chart). f(p) is +infinity where
// the step is refused.
template <class P, class F>
bool backtrack(const F& f, const P& p, const P& d, double f0, double slope, P& p_out,
               double& f_out) {
  double alpha = 1.0;
  for (int k = 0; k < 30; ++k, alpha *= 0.5) {
    const P q = p + alpha * d;
    const double fq = f(q);
    if (std::isfinite(fq) && fq <= f0 + 1e-4 * alpha * slope) {
      p_out = q;
      f_out = fq;
      return true;
    }
  }
  return false;
}

}  // namespace

TetMoveResult minimize_free(const TetLocalMesh& local, const Vec3& x0, const MoveSettings& s) {
  const Start st = start_at(local, x0, s);
  auto f = [&](const Vec3& y) { return value_at(local, y, st.valid, s.n, st.delta); };
  Vec3 x = x0;
  double fx = objective_value(local, x0, s.n, st.delta);
  int it = 0;
  for (; it < s.max_iterations; ++it) {
    const TetObjectiveValue v = objective(local, x, s.n, st.delta);
    if (!std::isfinite(v.value) || !v.gradient.allFinite()) break;
    Vec3 d = shifted_newton<3>(v.hessian, v.gradient);
    if (d.norm() < st.tol) break;
    Vec3 y;
    double fy;
    if (!backtrack(f, x, d, fx, v.gradient.dot(d), y, fy)) {
      d = -v.gradient;
      if (!backtrack(f, x, d, fx, v.gradient.dot(d), y, fy)) break;
    }
    const double step = (y - x).norm();
    x = y, fx = fy;
    if (step < st.tol) break;
  }
  return {x, fx, it, !st.valid && min_sigma(local, x) > 0.0};
}

TetSurfaceMoveResult minimize_on_surface(const TetLocalMesh& local, const SurfaceChart& chart,
                                         const Vec2& uv0, const MoveSettings& s) {
  const ChartPoint c0 = chart(uv0);
  const Start st = start_at(local, c0.x, s);
  auto f = [&](const Vec2& uv) {
    const ChartPoint c = chart(uv);
    return c.inside ? value_at(local, c.x, st.valid, s.n, st.delta)
                    : std::numeric_limits<double>::infinity();
  };
  Vec2 uv = uv0;
  Vec3 x = c0.x;
  double fx = objective_value(local, x, s.n, st.delta);
  int it = 0;
  for (; it < s.max_iterations; ++it) {
    const ChartPoint c = chart(uv);
    const TetObjectiveValue v = objective(local, c.x, s.n, st.delta);
    if (!std::isfinite(v.value) || !v.gradient.allFinite()) break;
    Eigen::Matrix<double, 3, 2> J;
    J << c.xu, c.xv;
    const Vec2 g = J.transpose() * v.gradient;
    Mat2 H = J.transpose() * v.hessian * J;
    if (c.has_second) {
      H(0, 0) += v.gradient.dot(c.xuu);
      H(0, 1) += v.gradient.dot(c.xuv);
      H(1, 0) += v.gradient.dot(c.xuv);
      H(1, 1) += v.gradient.dot(c.xvv);
    }
    Vec2 d = shifted_newton<2>(H, g);
    if ((J * d).norm() < st.tol) break;
    Vec2 next;
    double fn;
    if (!backtrack(f, uv, d, fx, g.dot(d), next, fn)) {
      d = -g;
      if (!backtrack(f, uv, d, fx, g.dot(d), next, fn)) break;
    }
    const Vec3 y = chart(next).x;
    const double step = (y - x).norm();
    uv = next, x = y, fx = fn;
    if (step < st.tol) break;
  }
  return {uv, x, fx, it, !st.valid && min_sigma(local, x) > 0.0};
}

TetCurveMoveResult minimize_on_curve(const TetLocalMesh& local, const CurveChart& chart, double t0,
                                     double t_lo, double t_hi, const MoveSettings& s) {
  const CurveChartPoint c0 = chart(t0);
  const Start st = start_at(local, c0.x, s);
  auto f = [&](double t) {
    if (t < t_lo || t > t_hi) return std::numeric_limits<double>::infinity();
    const CurveChartPoint c = chart(t);
    return c.inside ? value_at(local, c.x, st.valid, s.n, st.delta)
                    : std::numeric_limits<double>::infinity();
  };
  double t = t0;
  Vec3 x = c0.x;
  double fx = objective_value(local, x, s.n, st.delta);
  int it = 0;
  for (; it < s.max_iterations; ++it) {
    const CurveChartPoint c = chart(t);
    const TetObjectiveValue v = objective(local, c.x, s.n, st.delta);
    if (!std::isfinite(v.value) || !v.gradient.allFinite()) break;
    const double g = v.gradient.dot(c.xt);
    double h = c.xt.dot(v.hessian * c.xt);
    if (c.has_second) h += v.gradient.dot(c.xtt);
    // Newton where the curvature is positive, else a step of a tenth of the
    // local size downhill; either clipped to the interval.
    double d = h > 0 ? -g / h
                     : -std::copysign(0.1 * local_size(sigma_scale(local, c.x)), g) /
                           std::max(c.xt.norm(), 1e-300);
    d = std::clamp(t + d, t_lo, t_hi) - t;
    if (std::abs(d) * c.xt.norm() < st.tol) break;
    double next, fn;
    if (!backtrack(f, t, d, fx, g * d, next, fn)) break;
    const Vec3 y = chart(next).x;
    const double step = (y - x).norm();
    t = next, x = y, fx = fn;
    if (step < st.tol) break;
  }
  return {t, x, fx, it, !st.valid && min_sigma(local, x) > 0.0};
}

}  // namespace ralign
