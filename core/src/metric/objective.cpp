#include "metric/objective.hpp"

#include <cmath>
#include <limits>

#include "support/int_power.hpp"

namespace ralign {
namespace {

double cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

// With W the equilateral Jacobian and M = L^T L:
//   |S|^2 = 4/3 (e1.M e1 + e2.M e2 - e1.M e2),  det S = 2/sqrt(3) det L det[e1 e2],
// e1 = a - x, e2 = b - x (for M = I the plane formulas of section 3).
const double kSigmaFactor = 2.0 / std::sqrt(3.0);
const double kNormFactor = 4.0 / 3.0;

struct Triangle2 {
  double sigma;  // det S
  double F;      // |S|^2
};

double sigma_factor(const LocalMesh& local, int m) {
  const double r = local.target.empty() ? kSigmaFactor : local.det_r[m];
  return local.gram.empty() ? r : r * local.det_l[m];
}

// |S|^2 from the edges' metric Gram entries (e1.Me1, e1.Me2, e2.Me2).
double norm_of(const LocalMesh& local, int m, double g11, double g12, double g22) {
  if (local.target.empty()) return kNormFactor * (g11 + g22 - g12);
  const Mat2& P = local.target[m];
  return P(0, 0) * g11 + 2 * P(0, 1) * g12 + P(1, 1) * g22;
}

Triangle2 weighted_jacobian(const LocalMesh& local, int m, const Vec2& x) {
  const Vec2 e1 = local.a[m] - x, e2 = local.b[m] - x;
  Triangle2 t;
  t.sigma = cross(e1, e2) * sigma_factor(local, m);
  if (local.gram.empty()) {
    t.F = local.target.empty() ? kNormFactor * (e1.squaredNorm() + e2.squaredNorm() - e1.dot(e2))
                               : norm_of(local, m, e1.squaredNorm(), e1.dot(e2), e2.squaredNorm());
  } else {
    const Mat2& M = local.gram[m];
    const Vec2 m1 = M * e1;
    t.F = local.target.empty() ? kNormFactor * (e1.dot(m1) + e2.dot(M * e2) - e2.dot(m1))
                               : norm_of(local, m, e1.dot(m1), e2.dot(m1), e2.dot(M * e2));
  }
  return t;
}

inline double h_of(double s, double delta) {
  return delta == 0.0 ? s : 0.5 * (s + std::sqrt(s * s + 4.0 * delta * delta));
}

}  // namespace

void LocalMesh::add_target(double e11, double e12, double e22, double det_w) {
  Mat2 G;
  G << e11, e12, e12, e22;
  if (!(det_w > 1e-12 * (e11 + e22))) {  // flat or inverted: equilateral of the same size
    const double s2 = 0.5 * (e11 + e22);
    G << s2, 0.5 * s2, 0.5 * s2, s2;
    det_w = std::sqrt(0.75) * s2;
  }
  target.push_back(G.inverse());
  det_r.push_back(1.0 / det_w);
}

double h_sigma(double s, double delta) { return h_of(s, delta); }

double sigma(const Vec2& x, const Vec2& a, const Vec2& b) {
  return cross(a - x, b - x) * kSigmaFactor;
}

double min_sigma(const LocalMesh& local, const Vec2& x) {
  double s = std::numeric_limits<double>::infinity();
  for (int m = 0; m < local.size(); ++m)
    s = std::min(s, cross(local.a[m] - x, local.b[m] - x) * sigma_factor(local, m));
  return s;
}

double sigma_scale(const LocalMesh& local, const Vec2& x) {
  if (local.size() == 0) return 1.0;
  double sum = 0;
  for (int m = 0; m < local.size(); ++m) sum += 0.5 * weighted_jacobian(local, m, x).F;
  return sum / local.size();
}

double min_quality(const LocalMesh& local, const Vec2& x) {
  double q = std::numeric_limits<double>::infinity();
  for (int m = 0; m < local.size(); ++m) {
    const Triangle2 t = weighted_jacobian(local, m, x);
    q = std::min(q, 2.0 * t.sigma / t.F);
  }
  return q;
}

double choose_delta(double sigma_min, double scale, double fraction) {
  const double eps = fraction * scale;
  return sigma_min < eps ? std::sqrt(eps * (eps - sigma_min)) : 0.0;
}

namespace {

template <bool kRequireAbove>
double value_of(const LocalMesh& local, const Vec2& x, int n, double delta, double floor = 0.0) {
  double phi = 0;
  for (int m = 0; m < local.size(); ++m) {
    const Triangle2 t = weighted_jacobian(local, m, x);
    if (kRequireAbove && !(t.sigma > floor)) return std::numeric_limits<double>::infinity();
    const double h = h_of(t.sigma, delta);
    if (h <= 0.0) return std::numeric_limits<double>::infinity();
    const double f = t.F / (2.0 * h);
    phi += n == 1 ? f : int_power(f, n);
  }
  return phi;
}

}  // namespace

double objective_value(const LocalMesh& local, const Vec2& x, int n, double delta) {
  return value_of<false>(local, x, n, delta);
}

double objective_value_if_valid(const LocalMesh& local, const Vec2& x, int n, double delta) {
  return value_of<true>(local, x, n, delta);
}

double objective_value_if_above(const LocalMesh& local, const Vec2& x, int n, double delta,
                                double floor) {
  return value_of<true>(local, x, n, delta, floor);
}

ObjectiveValue objective(const LocalMesh& local, const Vec2& x, int n, double delta) {
  ObjectiveValue out;
  for (int m = 0; m < local.size(); ++m) {
    const Vec2& a = local.a[m];
    const Vec2& b = local.b[m];
    const Triangle2 t = weighted_jacobian(local, m, x);
    // |S|^2 is quadratic in x: gradient -4/3 M (e1 + e2), Hessian 8/3 M;
    // sigma is linear in x.
    const Vec2 sum = (a - x) + (b - x);
    const bool plain = local.gram.empty();
    Vec2 grad_F;
    Mat2 hess_F;
    if (local.target.empty()) {
      grad_F = -kNormFactor * (plain ? sum : Vec2(local.gram[m] * sum));
      hess_F = 2.0 * kNormFactor * (plain ? Mat2(Mat2::Identity()) : local.gram[m]);
    } else {
      // F = sum_ij P_ij e_i.M e_j: dF/dx = -2 M ((P11 + P12) e1 + (P12 + P22) e2).
      const Mat2& P = local.target[m];
      const Mat2 M = plain ? Mat2(Mat2::Identity()) : local.gram[m];
      grad_F = -2.0 * M * ((P(0, 0) + P(0, 1)) * (a - x) + (P(0, 1) + P(1, 1)) * (b - x));
      hess_F = 2.0 * (P(0, 0) + 2 * P(0, 1) + P(1, 1)) * M;
    }
    const Vec2 grad_s = sigma_factor(local, m) * Vec2(a.y() - b.y(), b.x() - a.x());
    const double s = t.sigma, F = t.F;
    // h and its derivatives in sigma.
    double h = s, h1 = 1.0, h2 = 0.0;
    if (delta != 0.0) {
      const double r = std::sqrt(s * s + 4.0 * delta * delta);
      h = 0.5 * (s + r);
      h1 = 0.5 * (1.0 + s / r);
      h2 = 2.0 * delta * delta / (r * r * r);
    }
    if (h <= 0.0) {
      out.value = std::numeric_limits<double>::infinity();
      return out;
    }
    // f = F g with g = 1 / (2 h(sigma)).
    const double g = 0.5 / h;
    const Vec2 grad_g = -h1 / (2.0 * h * h) * grad_s;
    const double g2 = -h2 / (2.0 * h * h) + h1 * h1 / (h * h * h);
    const double f = F * g;
    const Vec2 grad_f = g * grad_F + F * grad_g;
    const Mat2 hess_f = g * hess_F + grad_F * grad_g.transpose() + grad_g * grad_F.transpose() +
                        F * g2 * grad_s * grad_s.transpose();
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
