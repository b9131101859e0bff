#include "metric/triangle_energy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "support/int_power.hpp"

namespace ralign {
namespace {

TriangleTarget from_inverse(const Mat2& r) {
  TriangleTarget t;
  t.c.row(1) = r.row(0);
  t.c.row(2) = r.row(1);
  t.c.row(0) = -(r.row(0) + r.row(1));
  return t;
}

// S = [P Q; U V] at the vertices p.
struct Jacobian {
  double P, Q, U, V;
};

Jacobian jacobian(const TriangleTarget& t, const Vec2* p) {
  Jacobian j{0, 0, 0, 0};
  for (int v = 0; v < 3; ++v) {
    j.P += t.c(v, 0) * p[v].x();
    j.Q += t.c(v, 1) * p[v].x();
    j.U += t.c(v, 0) * p[v].y();
    j.V += t.c(v, 1) * p[v].y();
  }
  return j;
}

// d(z1, z2, w1, w2) / d(x0, y0, x1, y1, x2, y2).
Eigen::Matrix<double, 4, 6> zw_map(const TriangleTarget& t) {
  Eigen::Matrix<double, 4, 6> B;
  for (int v = 0; v < 3; ++v) {
    const double a = 0.5 * t.c(v, 0), b = 0.5 * t.c(v, 1);
    B.col(2 * v) << a, -b, a, b;
    B.col(2 * v + 1) << b, a, -b, a;
  }
  return B;
}

// f = (rho^2 + tau^2) / h(D), D = rho^2 - tau^2 = det S, and its derivatives
// in (rho, tau); fr / rho and ft / tau are kept apart, as they are the
// rotations' eigenvalues (finite at tau = 0). h(D) = D when delta = 0.
struct Polar {
  double f, fr_rho, ft_tau, frr, ftt, frt;
};

Polar polar(double r2, double t2, double rho, double tau, double delta) {
  const double N = r2 + t2, D = r2 - t2;
  if (delta == 0.0) {
    const double D2 = D * D, D3 = D2 * D;
    return {N / D,
            -4 * t2 / D2,
            4 * r2 / D2,
            4 * t2 * (3 * r2 + t2) / D3,
            4 * r2 * (r2 + 3 * t2) / D3,
            -8 * rho * tau * N / D3};
  }
  // h = (D + sqrt(D^2 + 4 delta^2)) / 2 and its derivatives in D.
  const double r = std::sqrt(D * D + 4 * delta * delta);
  const double h = 0.5 * (D + r), h1 = 0.5 * (1 + D / r), h2 = 2 * delta * delta / (r * r * r);
  const double h_2 = h * h, h_3 = h_2 * h;
  const double A = (h - N * h1) / h_2, B = (h + N * h1) / h_2;  // f_rho = 2 rho A, f_tau = 2 tau B
  const double dA_drho = -2 * rho * N * h2 / h_2 - 4 * rho * h1 * (h - N * h1) / h_3;
  const double dB_dtau = -2 * tau * N * h2 / h_2 + 4 * tau * h1 * (h + N * h1) / h_3;
  const double dA_dtau =
      (-4 * tau * h1 + 2 * tau * N * h2) / h_2 + 4 * tau * h1 * (h - N * h1) / h_3;
  return {
      N / h, 2 * A, 2 * B, 2 * A + 2 * rho * dA_drho, 2 * B + 2 * tau * dB_dtau, 2 * rho * dA_dtau};
}

// Phi = f^n: its value and the factors that turn f's derivatives into Phi's.
struct Power {
  double value, d1, d2;  // Phi, dPhi/df, d2Phi/df2
};

Power power(double f, int n) {
  if (n == 1) return {f, 1.0, 0.0};
  return {int_power(f, n), n * int_power(f, n - 1), n * (n - 1.0) * int_power(f, n - 2)};
}

}  // namespace

TriangleTarget ideal_target() {
  Mat2 r;
  r << 1.0, -1.0 / std::sqrt(3.0), 0.0, 2.0 / std::sqrt(3.0);
  return from_inverse(r);
}

TriangleTarget reference_target(const Vec2& r0, const Vec2& r1, const Vec2& r2) {
  Mat2 w;
  w.col(0) = r1 - r0;
  w.col(1) = r2 - r0;
  const double det = w.determinant();
  if (!(det > 1e-12 * w.squaredNorm())) return ideal_target();
  return from_inverse(w.inverse());
}

double triangle_energy(const TriangleTarget& t, const Vec2* p, int n, double delta) {
  const Jacobian j = jacobian(t, p);
  const double D = j.P * j.V - j.Q * j.U;
  if (delta == 0.0 && !(D > 0.0)) return std::numeric_limits<double>::infinity();
  const double h = delta == 0.0 ? D : 0.5 * (D + std::sqrt(D * D + 4 * delta * delta));
  const double f = (j.P * j.P + j.Q * j.Q + j.U * j.U + j.V * j.V) / (2 * h);
  return n == 1 ? f : int_power(f, n);
}

namespace {

// The conformal (z) and anti-conformal (w) parts of S, and their norms.
struct Parts {
  double z1, z2, w1, w2, rho, tau;
};

Parts parts(const Jacobian& j) {
  Parts q{0.5 * (j.P + j.V), 0.5 * (j.U - j.Q), 0.5 * (j.P - j.V), 0.5 * (j.U + j.Q), 0, 0};
  // sqrt rather than std::hypot (a twentieth of the global phase): S's
  // entries are element-sized, far from overflow.
  q.rho = std::sqrt(q.z1 * q.z1 + q.z2 * q.z2);
  q.tau = std::sqrt(q.w1 * q.w1 + q.w2 * q.w2);
  return q;
}

bool outside(double D, double delta) { return delta == 0.0 && !(D > 0.0); }

}  // namespace

double triangle_energy(const TriangleTarget& t, const Vec2* p, int n, Vec6& gradient,
                       double delta) {
  const Jacobian j = jacobian(t, p);
  const double D = j.P * j.V - j.Q * j.U;
  if (outside(D, delta)) {
    gradient.setZero();
    return std::numeric_limits<double>::infinity();
  }
  const Parts z = parts(j);
  const Polar q = polar(z.rho * z.rho, z.tau * z.tau, z.rho, z.tau, delta);
  const Power pw = power(q.f, n);
  // d Phi / dz = Phi' f_rho z / rho, d Phi / dw = Phi' f_tau w / tau.
  const double kz = pw.d1 * q.fr_rho, kw = pw.d1 * q.ft_tau;
  const Eigen::Vector4d g(kz * z.z1, kz * z.z2, kw * z.w1, kw * z.w2);
  gradient = zw_map(t).transpose() * g;
  return pw.value;
}

double triangle_energy(const TriangleTarget& t, const Vec2* p, int n, Vec6& gradient, Mat6& hessian,
                       double delta, bool project) {
  const Jacobian j = jacobian(t, p);
  const double D = j.P * j.V - j.Q * j.U;
  if (outside(D, delta)) {
    gradient.setZero();
    hessian.setZero();
    return std::numeric_limits<double>::infinity();
  }
  const Parts z = parts(j);
  const double rho = z.rho, tau = z.tau;
  const Polar q = polar(rho * rho, tau * tau, rho, tau, delta);
  const Power pw = power(q.f, n);
  // Phi's derivatives in (rho, tau).
  const double fr = q.fr_rho * rho, ft = q.ft_tau * tau;
  const double Prr = pw.d2 * fr * fr + pw.d1 * q.frr;
  const double Ptt = pw.d2 * ft * ft + pw.d1 * q.ftt;
  const double Prt = pw.d2 * fr * ft + pw.d1 * q.frt;
  // Unit directions in (z1, z2, w1, w2): radial and rotation of z and of w
  // (w's direction is arbitrary at w = 0, where the w block is isotropic).
  const bool flat_z = !(rho > 1e-300);  // S anti-conformal: only when untangling
  const Eigen::Vector4d zr =
      flat_z ? Eigen::Vector4d(1, 0, 0, 0) : Eigen::Vector4d(z.z1 / rho, z.z2 / rho, 0, 0);
  const Eigen::Vector4d zt =
      flat_z ? Eigen::Vector4d(0, 1, 0, 0) : Eigen::Vector4d(-z.z2 / rho, z.z1 / rho, 0, 0);
  const bool round = tau <= 1e-12 * rho;
  const Eigen::Vector4d wr =
      round ? Eigen::Vector4d(0, 0, 1, 0) : Eigen::Vector4d(0, 0, z.w1 / tau, z.w2 / tau);
  const Eigen::Vector4d wt =
      round ? Eigen::Vector4d(0, 0, 0, 1) : Eigen::Vector4d(0, 0, -z.w2 / tau, z.w1 / tau);
  const Eigen::Matrix<double, 4, 6> B = zw_map(t);
  gradient = B.transpose() * (pw.d1 * fr * zr + pw.d1 * ft * wr);
  // The Hessian in (z, w), sum of lambda e e^T / |e|^2, then seen through B.
  Eigen::Matrix4d h4 = Eigen::Matrix4d::Zero();
  auto add = [&](double lambda, const Eigen::Vector4d& e, double e2) {
    if (lambda <= 0.0 && project) return;  // negative curvature clamped
    h4.noalias() += (lambda / e2) * e * e.transpose();
  };
  add(pw.d1 * q.fr_rho, zt, 1.0);
  add(pw.d1 * q.ft_tau, wt, 1.0);
  // The radial block [Prr Prt; Prt Ptt] in (zr, wr).
  if (std::abs(Prt) <= 1e-14 * (std::abs(Prr) + std::abs(Ptt))) {
    add(Prr, zr, 1.0);
    add(Ptt, wr, 1.0);
  } else {
    const double mean = 0.5 * (Prr + Ptt), half = 0.5 * (Prr - Ptt);
    const double disc = std::sqrt(half * half + Prt * Prt);
    for (const double lambda : {mean + disc, mean - disc}) {
      // Eigenvector (Prt, b), scaled to its largest entry so that its
      // squared norm (in [1, 2]) neither overflows nor needs a square root.
      const double b = lambda - Prr, scale = std::max(std::abs(Prt), std::abs(b));
      const double a1 = Prt / scale, a2 = b / scale;
      add(lambda, a1 * zr + a2 * wr, a1 * a1 + a2 * a2);
    }
  }
  hessian.noalias() = B.transpose() * h4 * B;
  return pw.value;
}

}  // namespace ralign
