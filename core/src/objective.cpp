#include "ralign/objective.hpp"

#include <cmath>
#include <limits>

namespace ralign {
namespace {

// With W the equilateral Jacobian, |S|^2 = 4/3 (|e1|^2 + |e2|^2 - e1.e2) and
// det S = 2/sqrt(3) det[e1 e2], e1 = a - x, e2 = b - x.
const double kSigmaFactor = 2.0 / std::sqrt(3.0);
const double kNormFactor = 4.0 / 3.0;

double norm2(const Vec2& e1, const Vec2& e2) {
  return kNormFactor * (e1.squaredNorm() + e2.squaredNorm() - e1.dot(e2));
}

double cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

}  // namespace

double sigma(const Vec2& x, const Vec2& a, const Vec2& b) {
  return kSigmaFactor * cross(a - x, b - x);
}

double min_sigma(const LocalMesh& local, const Vec2& x) {
  double s = std::numeric_limits<double>::infinity();
  for (int m = 0; m < local.size(); ++m) s = std::min(s, sigma(x, local.a[m], local.b[m]));
  return s;
}

double sigma_scale(const LocalMesh& local, const Vec2& x) {
  if (local.size() == 0) return 1.0;
  double sum = 0;
  for (int m = 0; m < local.size(); ++m) sum += 0.5 * norm2(local.a[m] - x, local.b[m] - x);
  return sum / local.size();
}

double min_quality(const LocalMesh& local, const Vec2& x) {
  double q = std::numeric_limits<double>::infinity();
  for (int m = 0; m < local.size(); ++m) {
    const Vec2 e1 = local.a[m] - x, e2 = local.b[m] - x;
    q = std::min(q, 2.0 * kSigmaFactor * cross(e1, e2) / norm2(e1, e2));
  }
  return q;
}

double h_sigma(double s, double delta) {
  if (delta == 0.0) return s;
  return 0.5 * (s + std::sqrt(s * s + 4.0 * delta * delta));
}

double choose_delta(double sigma_min, double scale) {
  const double eps = 1e-3 * scale;
  return sigma_min < eps ? std::sqrt(eps * (eps - sigma_min)) : 0.0;
}

double objective_value(const LocalMesh& local, const Vec2& x, int n, double delta) {
  double phi = 0;
  for (int m = 0; m < local.size(); ++m) {
    const Vec2 e1 = local.a[m] - x, e2 = local.b[m] - x;
    const double h = h_sigma(kSigmaFactor * cross(e1, e2), delta);
    if (h <= 0.0) return std::numeric_limits<double>::infinity();
    const double f = norm2(e1, e2) / (2.0 * h);
    phi += n == 1 ? f : std::pow(f, n);
  }
  return phi;
}

ObjectiveValue objective(const LocalMesh& local, const Vec2& x, int n, double delta) {
  ObjectiveValue out;
  const Mat2 hess_F = 2.0 * kNormFactor * Mat2::Identity();
  for (int m = 0; m < local.size(); ++m) {
    const Vec2& a = local.a[m];
    const Vec2& b = local.b[m];
    const Vec2 e1 = a - x, e2 = b - x;
    const double s = kSigmaFactor * cross(e1, e2);
    const Vec2 grad_s = kSigmaFactor * Vec2(a.y() - b.y(), b.x() - a.x());
    const double F = norm2(e1, e2);
    const Vec2 grad_F = kNormFactor * (2.0 * x - a - b);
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
      const double fn1 = std::pow(f, n - 1);
      out.value += fn1 * f;
      out.gradient += n * fn1 * grad_f;
      out.hessian += n * (fn1 * hess_f + (n - 1) * std::pow(f, n - 2) * grad_f * grad_f.transpose());
    }
  }
  return out;
}

}  // namespace ralign
