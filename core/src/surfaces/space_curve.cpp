// Each piece is solved for its second derivatives M_i = Q''(u_i) in the
// chord-length parameter u; segment i then has, in its local parameter
// t = (u - u_i) / h_i, the coefficients a, b, c, d.
#include "surfaces/space_curve.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "ralign/errors.hpp"

namespace ralign {
namespace {

// Tridiagonal solve (sub, diag, sup) X = rhs in place, no pivoting: the
// spline systems are strictly diagonally dominant.
void solve_tridiagonal(const std::vector<double>& sub, std::vector<double> diag,
                       const std::vector<double>& sup, Eigen::MatrixXd& rhs) {
  const int n = static_cast<int>(diag.size());
  for (int i = 1; i < n; ++i) {
    const double w = sub[i] / diag[i - 1];
    diag[i] -= w * sup[i - 1];
    rhs.row(i) -= w * rhs.row(i - 1);
  }
  rhs.row(n - 1) /= diag[n - 1];
  for (int i = n - 2; i >= 0; --i) rhs.row(i) = (rhs.row(i) - sup[i] * rhs.row(i + 1)) / diag[i];
}

// The cyclic system with corners A(0, n-1) = A(n-1, 0) = corner: the
// tridiagonal part with A(0,0) and A(n-1,n-1) adjusted, corrected by
// Sherman-Morrison for the rank-one rest (u v^T, u = (g, 0.., corner),
// v = (1, 0.., corner / g), g = -A(0,0)).
void solve_cyclic(const std::vector<double>& sub, std::vector<double> diag,
                  const std::vector<double>& sup, double corner, Eigen::MatrixXd& rhs) {
  const int n = static_cast<int>(diag.size());
  const int k = static_cast<int>(rhs.cols());
  const double g = -diag[0];
  diag[0] -= g;
  diag[n - 1] -= corner * corner / g;
  Eigen::MatrixXd sys(n, k + 1);
  sys.leftCols(k) = rhs;
  sys.col(k).setZero();
  sys(0, k) = g;
  sys(n - 1, k) = corner;
  solve_tridiagonal(sub, diag, sup, sys);
  const Eigen::VectorXd z = sys.col(k);
  const double denom = 1.0 + z[0] + corner * z[n - 1] / g;
  for (int c = 0; c < k; ++c) {
    const double vy = sys(0, c) + corner * sys(n - 1, c) / g;
    rhs.col(c) = sys.col(c) - z * (vy / denom);
  }
}

std::vector<double> chords(const std::vector<Vec3>& p) {
  std::vector<double> h(p.size() - 1);
  for (size_t i = 0; i + 1 < p.size(); ++i) h[i] = (p[i + 1] - p[i]).norm();
  return h;
}

// Right-hand side of the C2 condition at a point between chords h0 and h1.
Vec3 c2_rhs(const Vec3& prev, const Vec3& cur, const Vec3& next, double h0, double h1) {
  return 6.0 * ((next - cur) / h1 - (cur - prev) / h0);
}

// Natural spline (Q'' = 0 at both ends) through p with chords h.
std::vector<Vec3> natural_second_derivatives(const std::vector<Vec3>& p,
                                             const std::vector<double>& h) {
  const int m = static_cast<int>(h.size());
  std::vector<Vec3> M(p.size(), Vec3::Zero());
  if (m < 2) return M;
  const int k = m - 1;  // unknowns M_1 .. M_m-1
  std::vector<double> sub(k), diag(k), sup(k);
  Eigen::MatrixXd rhs(k, 3);
  for (int r = 0; r < k; ++r) {
    const int i = r + 1;
    sub[r] = h[i - 1];
    diag[r] = 2.0 * (h[i - 1] + h[i]);
    sup[r] = h[i];
    rhs.row(r) = c2_rhs(p[i - 1], p[i], p[i + 1], h[i - 1], h[i]).transpose();
  }
  solve_tridiagonal(sub, diag, sup, rhs);
  for (int r = 0; r < k; ++r) M[r + 1] = rhs.row(r).transpose();
  return M;
}

// Periodic spline through p and back to p[0]; h has p.size() chords, the
// last the closing one.
std::vector<Vec3> periodic_second_derivatives(const std::vector<Vec3>& p,
                                              const std::vector<double>& h) {
  const int n = static_cast<int>(p.size());
  std::vector<double> sub(n), diag(n), sup(n);
  Eigen::MatrixXd rhs(n, 3);
  for (int i = 0; i < n; ++i) {
    const int prev = (i + n - 1) % n;
    sub[i] = h[prev];
    diag[i] = 2.0 * (h[prev] + h[i]);
    sup[i] = h[i];
    rhs.row(i) = c2_rhs(p[prev], p[i], p[(i + 1) % n], h[prev], h[i]).transpose();
  }
  solve_cyclic(sub, diag, sup, h[n - 1], rhs);
  std::vector<Vec3> M(n);
  for (int i = 0; i < n; ++i) M[i] = rhs.row(i).transpose();
  return M;
}

// The segment from p0 to p1 with second derivatives m0, m1 over a chord h,
// in t = (u - u_i) / h (a derivative of order r carries h^r); d closes
// a + b + c + d = p1.
CubicSegment3 make_segment(const Vec3& p0, const Vec3& p1, const Vec3& m0, const Vec3& m1,
                           double h) {
  const double h2 = h * h;
  CubicSegment3 s;
  s.a = p0;
  s.b = (p1 - p0) - h2 * (2.0 * m0 + m1) / 6.0;
  s.c = 0.5 * h2 * m0;
  s.d = (p1 - p0) - s.b - s.c;
  return s;
}

// Point index runs of the natural pieces between corners (wrapping for a
// closed curve; one corner on a closed curve gives one piece from it back to it).
std::vector<std::vector<int>> pieces(int n, bool closed, const std::vector<int>& corners) {
  std::vector<int> breaks;
  if (closed) {
    breaks = corners;
    breaks.push_back(corners.front() + n);
  } else {
    breaks.push_back(0);
    for (int c : corners)
      if (c > 0 && c < n - 1) breaks.push_back(c);
    breaks.push_back(n - 1);
  }
  std::vector<std::vector<int>> out;
  for (size_t k = 0; k + 1 < breaks.size(); ++k) {
    std::vector<int> piece;
    for (int j = breaks[k]; j <= breaks[k + 1]; ++j) piece.push_back(j % n);
    out.push_back(std::move(piece));
  }
  return out;
}

void build_natural(SpaceCurve& c, const std::vector<int>& index) {
  std::vector<Vec3> p;
  for (int i : index) p.push_back(c.points[i]);
  const std::vector<double> h = chords(p);
  const std::vector<Vec3> M = natural_second_derivatives(p, h);
  for (size_t j = 0; j < h.size(); ++j)
    c.segments[index[j]] = make_segment(p[j], p[j + 1], M[j], M[j + 1], h[j]);
}

void build_periodic(SpaceCurve& c) {
  const int n = static_cast<int>(c.points.size());
  std::vector<Vec3> p = c.points;
  p.push_back(c.points.front());
  const std::vector<double> h = chords(p);
  const std::vector<Vec3> M = periodic_second_derivatives(c.points, h);
  for (int i = 0; i < n; ++i)
    c.segments[i] = make_segment(p[i], p[i + 1], M[i], M[(i + 1) % n], h[i]);
}

void check_points(const std::vector<Vec3>& points, bool closed, const std::vector<int>& corners,
                  const std::string& name) {
  const int n = static_cast<int>(points.size());
  if (n < (closed ? 3 : 2)) {
    throw CurveError(name + ": " + std::to_string(n) + " points, a " +
                     (closed ? "closed" : "open") + " curve needs at least " +
                     (closed ? "3" : "2"));
  }
  Box3 box;
  for (int i = 0; i < n; ++i) {
    if (!points[i].allFinite())
      throw CurveError(name + ": point " + std::to_string(i) + " is not finite");
    box.extend(points[i]);
  }
  const double tiny = 1e-12 * std::max((box.hi - box.lo).norm(), 1e-300);
  for (int i = 0; i < (closed ? n : n - 1); ++i) {
    if ((points[(i + 1) % n] - points[i]).norm() > tiny) continue;
    throw CurveError(name + ": points " + std::to_string(i) + " and " +
                     std::to_string((i + 1) % n) + " coincide");
  }
  for (int c : corners)
    if (c < 0 || c >= n)
      throw CurveError(name + ": corner " + std::to_string(c) + " is not a point index");
}

// 8-point Gauss-Legendre rule on [t0, t1] for |Q'(t)|.
double gauss_legendre8(const CubicSegment3& s, double t0, double t1) {
  static constexpr double x[4] = {0.18343464249564980494, 0.52553240991632898582,
                                  0.79666647741362673959, 0.96028985649753623168};
  static constexpr double w[4] = {0.36268378337836198297, 0.31370664587788728734,
                                  0.22238103445337447054, 0.10122853629037625915};
  const double mid = 0.5 * (t0 + t1), half = 0.5 * (t1 - t0);
  double sum = 0.0;
  for (int k = 0; k < 4; ++k)
    sum += w[k] * (s.d1(mid - half * x[k]).norm() + s.d1(mid + half * x[k]).norm());
  return half * sum;
}

double adaptive_length(const CubicSegment3& s, double t0, double t1, double whole, int depth) {
  const double mid = 0.5 * (t0 + t1);
  const double left = gauss_legendre8(s, t0, mid), right = gauss_legendre8(s, mid, t1);
  if (depth == 0 || std::abs(left + right - whole) <= 1e-13 * std::abs(left + right))
    return left + right;
  return adaptive_length(s, t0, mid, left, depth - 1) +
         adaptive_length(s, mid, t1, right, depth - 1);
}

// g(t) = (Q(t) - p) . Q'(t), half the slope of |Q(t) - p|^2.
double half_slope(const CubicSegment3& s, const Vec3& p, double t) {
  return (s.eval(t) - p).dot(s.d1(t));
}

// Safeguarded Newton for the root of g in [lo, hi] with g(lo) < 0 < g(hi):
// Newton steps that stay in the shrinking bracket, bisection otherwise.
double refine_minimum(const CubicSegment3& s, const Vec3& p, double lo, double hi) {
  double t = 0.5 * (lo + hi);
  for (int it = 0; it < 100 && hi - lo > 1e-16; ++it) {
    const Vec3 r = s.eval(t) - p, q1 = s.d1(t);
    const double g = r.dot(q1);
    if (g == 0.0) return t;
    (g < 0.0 ? lo : hi) = t;
    const double dg = q1.squaredNorm() + r.dot(s.d2(t));
    double next = 0.5 * (lo + hi);
    if (dg > 0.0 && t - g / dg > lo && t - g / dg < hi) next = t - g / dg;
    if (std::abs(next - t) <= 1e-16) return next;
    t = next;
  }
  return t;
}

}  // namespace

std::array<Vec3, 4> CubicSegment3::bezier() const {
  return {a, a + b / 3.0, a + (2.0 * b + c) / 3.0, a + b + c + d};
}

CubicSegment3 CubicSegment3::from_bezier(const std::array<Vec3, 4>& u) {
  // The inverse of eq. (6).
  CubicSegment3 s;
  s.a = u[0];
  s.b = 3.0 * (u[1] - u[0]);
  s.c = 3.0 * (u[2] - 2.0 * u[1] + u[0]);
  s.d = u[3] - 3.0 * u[2] + 3.0 * u[1] - u[0];
  return s;
}

Box3 CubicSegment3::bbox() const {
  const Vec3 pad = 8.0 * std::numeric_limits<double>::epsilon() *
                   (a.cwiseAbs() + b.cwiseAbs() + c.cwiseAbs() + d.cwiseAbs());
  Box3 box;
  for (const Vec3& u : bezier()) box.extend(u);
  box.lo -= pad;
  box.hi += pad;
  return box;
}

double CubicSegment3::length(double t0, double t1) const {
  if (t0 == t1) return 0.0;
  return adaptive_length(*this, t0, t1, gauss_legendre8(*this, t0, t1), 8);
}

double CubicSegment3::closest_t(const Vec3& p) const {
  // |Q(t) - p|^2 is a sextic with at most three minima in [0, 1]: refine
  // every sampled sign change of its slope from - to + and keep the best of
  // those and the samples, ends included.
  constexpr int kIntervals = 16;
  double best_t = 0.0, best_f = (eval(0.0) - p).squaredNorm();
  auto consider = [&](double t) {
    const double f = (eval(t) - p).squaredNorm();
    if (f < best_f) best_f = f, best_t = t;
  };
  double prev_t = 0.0, prev_g = half_slope(*this, p, 0.0);
  for (int k = 1; k <= kIntervals; ++k) {
    const double t = static_cast<double>(k) / kIntervals;
    const double g = half_slope(*this, p, t);
    consider(t);
    if (prev_g < 0.0 && g > 0.0) consider(refine_minimum(*this, p, prev_t, t));
    prev_t = t, prev_g = g;
  }
  return best_t;
}

std::array<Vec3, 4> SpaceCurve::bezier(int segment) const {
  std::array<Vec3, 4> u = segments[segment].bezier();
  u[0] = points[segment];
  u[3] = points[(segment + 1) % points.size()];
  return u;
}

double SpaceCurve::arc(int segment, double t) const {
  if (t == 0.0) return arc_start[segment];
  return arc_start[segment] + segments[segment].length(0.0, t);
}

Box3 SpaceCurve::bbox() const {
  Box3 box;
  for (const CubicSegment3& s : segments) box.extend(s.bbox());
  return box;
}

CurveHit SpaceCurve::closest(const Vec3& p) const {
  // Segments nearest by their boxes first; stop at a box farther than the best.
  std::vector<std::pair<double, int>> order;
  for (int i = 0; i < num_segments(); ++i)
    order.emplace_back(segments[i].bbox().squared_distance(p), i);
  std::sort(order.begin(), order.end());
  CurveHit best;
  double best2 = std::numeric_limits<double>::infinity();
  for (const auto& [box2, i] : order) {
    if (box2 > best2) break;
    const double t = segments[i].closest_t(p);
    const Vec3 q = segments[i].eval(t);
    const double d2 = (q - p).squaredNorm();
    if (d2 < best2 || (d2 == best2 && i < best.segment)) {
      best2 = d2;
      best = {i, t, q, std::sqrt(d2)};
    }
  }
  return best;
}

SpaceCurve build_space_curve(const std::vector<Vec3>& points, bool closed,
                             const std::vector<int>& corners, const std::string& name) {
  check_points(points, closed, corners, name);
  SpaceCurve c;
  c.closed = closed;
  c.points = points;
  c.corners = corners;
  std::sort(c.corners.begin(), c.corners.end());
  c.corners.erase(std::unique(c.corners.begin(), c.corners.end()), c.corners.end());
  const int n = static_cast<int>(points.size());
  c.segments.resize(closed ? n : n - 1);
  if (closed && c.corners.empty()) {
    build_periodic(c);
  } else {
    for (const auto& piece : pieces(n, closed, c.corners)) build_natural(c, piece);
  }
  c.arc_start.assign(1, 0.0);
  for (const CubicSegment3& s : c.segments) c.arc_start.push_back(c.arc_start.back() + s.length());
  return c;
}

}  // namespace ralign
