#include "metric/tet_objective.hpp"

#include <cmath>
#include <limits>

#include "metric/tet_quality.hpp"
#include "support/int_power.hpp"

namespace ralign {
namespace {

// For W the unit regular tetrahedron: det S = sqrt(2) det[e1 e2 e3] and
// |S|^2 = 3/2 sum_i |e_i|^2 - sum_i<j e_i . e_j (half the sum of the squared
// edge lengths), with e_i = a - x, b - x, c - x.
const double kSigmaFactor = std::sqrt(2.0);

struct TetTerms {
  double sigma;  // det S
  double F;      // |S|^2
};

double sigma_factor(const TetLocalMesh& local, int m) {
  return local.target.empty() ? kSigmaFactor : local.det_r[m];
}

TetTerms terms(const TetLocalMesh& local, int m, const Vec3& x) {
  const Vec3 e1 = local.a[m] - x, e2 = local.b[m] - x, e3 = local.c[m] - x;
  TetTerms t;
  t.sigma = e1.dot(e2.cross(e3)) * sigma_factor(local, m);
  if (local.target.empty()) {
    t.F = 1.5 * (e1.squaredNorm() + e2.squaredNorm() + e3.squaredNorm()) -
          (e1.dot(e2) + e1.dot(e3) + e2.dot(e3));
  } else {
    const Mat3& P = local.target[m];
    t.F = P(0, 0) * e1.squaredNorm() + P(1, 1) * e2.squaredNorm() + P(2, 2) * e3.squaredNorm() +
          2.0 * (P(0, 1) * e1.dot(e2) + P(0, 2) * e1.dot(e3) + P(1, 2) * e2.dot(e3));
  }
  return t;
}

// One term |S|^2 / (3 h^(2/3)), +infinity where h <= 0.
inline double term_value(const TetTerms& t, double delta) {
  const double h = h_sigma(t.sigma, delta);
  if (h <= 0.0) return std::numeric_limits<double>::infinity();
  return t.F / (3.0 * std::cbrt(h * h));
}

template <bool kRequireAbove>
double value_of(const TetLocalMesh& local, const Vec3& x, int n, double delta, double floor = 0) {
  double phi = 0;
  for (int m = 0; m < local.size(); ++m) {
    const TetTerms t = terms(local, m, x);
    if (kRequireAbove && !(t.sigma > floor)) return std::numeric_limits<double>::infinity();
    const double f = term_value(t, delta);
    if (!std::isfinite(f)) return f;
    phi += n == 1 ? f : int_power(f, n);
  }
  return phi;
}

// |S|^2 is quadratic in x, sigma linear: their gradients and the constant
// Hessian of |S|^2.
struct TermDerivatives {
  Vec3 grad_F, grad_s;
  double hess_F;  // the Hessian of |S|^2 is hess_F I
};

TermDerivatives derivatives(const TetLocalMesh& local, int m, const Vec3& x) {
  const Vec3& a = local.a[m];
  const Vec3 e1 = a - x, e2 = local.b[m] - x, e3 = local.c[m] - x;
  TermDerivatives d;
  // d det[e1 e2 e3] / dx = -(b - a) x (c - a).
  d.grad_s = -sigma_factor(local, m) * (local.b[m] - a).cross(local.c[m] - a);
  if (local.target.empty()) {
    d.grad_F = -(e1 + e2 + e3);
    d.hess_F = 3.0;
  } else {
    // F = sum_ij P_ij e_i . e_j: dF/dx = -2 sum_j (P 1)_j e_j, d2F/dx2 = 2 (1^T P 1) I.
    const Mat3& P = local.target[m];
    const Vec3 rows = P.rowwise().sum();
    d.grad_F = -2.0 * (rows[0] * e1 + rows[1] * e2 + rows[2] * e3);
    d.hess_F = 2.0 * rows.sum();
  }
  return d;
}

}  // namespace

void TetLocalMesh::add_target(const Mat3& gram, double det_w) {
  Mat3 G = gram;
  const double s2 = G.trace() / 3.0;  // mean squared edge from the free node
  if (!(det_w > 1e-12 * s2 * std::sqrt(s2))) {
    // Flat or inverted: the regular tetrahedron with that mean squared edge.
    G = 0.5 * s2 * (Mat3::Identity() + Mat3::Ones());
    det_w = s2 * std::sqrt(s2) / std::sqrt(2.0);
  }
  target.push_back(G.inverse());
  det_r.push_back(1.0 / det_w);
}

void TetLocalMesh::add_target(const Vec3& e1, const Vec3& e2, const Vec3& e3) {
  Mat3 W;
  W << e1, e2, e3;
  add_target(W.transpose() * W, W.determinant());
}

double sigma(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c) {
  return tet_sigma(x, a, b, c);
}

double min_sigma(const TetLocalMesh& local, const Vec3& x) {
  double s = std::numeric_limits<double>::infinity();
  for (int m = 0; m < local.size(); ++m) s = std::min(s, terms(local, m, x).sigma);
  return s;
}

double sigma_scale(const TetLocalMesh& local, const Vec3& x) {
  if (local.size() == 0) return 1.0;
  double sum = 0;
  for (int m = 0; m < local.size(); ++m) {
    const double F3 = terms(local, m, x).F / 3.0;
    sum += F3 * std::sqrt(F3);
  }
  return sum / local.size();
}

double min_quality(const TetLocalMesh& local, const Vec3& x) {
  double q = std::numeric_limits<double>::infinity();
  for (int m = 0; m < local.size(); ++m) {
    const TetTerms t = terms(local, m, x);
    q = std::min(q, mean_ratio_of(t.sigma, t.F));
  }
  return q;
}

double objective_value(const TetLocalMesh& local, const Vec3& x, int n, double delta) {
  return value_of<false>(local, x, n, delta);
}

double objective_value_if_valid(const TetLocalMesh& local, const Vec3& x, int n, double delta) {
  return value_of<true>(local, x, n, delta);
}

double objective_value_if_above(const TetLocalMesh& local, const Vec3& x, int n, double delta,
                                double floor) {
  return value_of<true>(local, x, n, delta, floor);
}

TetObjectiveValue objective(const TetLocalMesh& local, const Vec3& x, int n, double delta) {
  TetObjectiveValue out;
  for (int m = 0; m < local.size(); ++m) {
    const TetTerms t = terms(local, m, x);
    const TermDerivatives d = derivatives(local, m, x);
    // h and its derivatives in sigma (eq. 2).
    double h = t.sigma, h1 = 1.0, h2 = 0.0;
    if (delta != 0.0) {
      const double r = std::sqrt(t.sigma * t.sigma + 4.0 * delta * delta);
      h = 0.5 * (t.sigma + r);
      h1 = 0.5 * (1.0 + t.sigma / r);
      h2 = 2.0 * delta * delta / (r * r * r);
    }
    if (h <= 0.0) {
      out.value = std::numeric_limits<double>::infinity();
      return out;
    }
    // f = F g(sigma), g = h^(-2/3) / 3:
    //   g' = -(2/3) g h1 / h,   g'' = (2/3) g ((5/3) h1^2 / h^2 - h2 / h).
    const double g = 1.0 / (3.0 * std::cbrt(h * h));
    const double g1 = -2.0 / 3.0 * g * h1 / h;
    const double g2 = 2.0 / 3.0 * g * (5.0 / 3.0 * h1 * h1 / (h * h) - h2 / h);
    const double f = t.F * g;
    const Vec3 grad_f = g * d.grad_F + t.F * g1 * d.grad_s;
    const Mat3 cross_terms = d.grad_F * d.grad_s.transpose();
    const Mat3 hess_f = g * d.hess_F * Mat3::Identity() +
                        g1 * (cross_terms + cross_terms.transpose()) +
                        t.F * g2 * d.grad_s * d.grad_s.transpose();
    if (n == 1) {
      out.value += f;
      out.gradient += grad_f;
      out.hessian += hess_f;
    } else {
      const double fn1 = int_power(f, n - 1);
      out.value += fn1 * f;
      out.gradient += n * fn1 * grad_f;
      out.hessian +=
          n * (fn1 * hess_f + (n - 1) * int_power(f, n - 2) * grad_f * grad_f.transpose());
    }
  }
  return out;
}

}  // namespace ralign
