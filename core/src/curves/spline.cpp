// Parametric cubic splines of section 4.1 and their Bezier form (eq. 6).
//
// Each spline is solved for its second derivatives M_i = Q''(u_i) with respect
// to the chord-length parameter u (eq. 5); segment i then has, in its local
// parameter t = (u - u_i) / h_i, the coefficients a, b, c, d of Q_i(t).
#include "ralign/spline.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "ralign/errors.hpp"

namespace ralign {
namespace {

// ---------------------------------------------------------------------------
// Linear algebra

// Solves the tridiagonal system (sub, diag, sup) X = rhs in place (Thomas
// algorithm, no pivoting: the spline systems are strictly diagonally
// dominant). sub[0] and sup[n-1] are unused.
void solve_tridiagonal(const Eigen::VectorXd& sub, Eigen::VectorXd diag, const Eigen::VectorXd& sup,
                       Eigen::MatrixXd& rhs) {
  const Eigen::Index n = diag.size();
  for (Eigen::Index i = 1; i < n; ++i) {
    const double w = sub[i] / diag[i - 1];
    diag[i] -= w * sup[i - 1];
    rhs.row(i) -= w * rhs.row(i - 1);
  }
  rhs.row(n - 1) /= diag[n - 1];
  for (Eigen::Index i = n - 2; i >= 0; --i) {
    rhs.row(i) = (rhs.row(i) - sup[i] * rhs.row(i + 1)) / diag[i];
  }
}

// Solves the cyclic tridiagonal system whose corners are A(0, n-1) = beta and
// A(n-1, 0) = alpha, by Sherman-Morrison on top of the Thomas algorithm: O(n).
// rhs has two columns (x and y); n >= 3.
void solve_cyclic(const Eigen::VectorXd& sub, Eigen::VectorXd diag, const Eigen::VectorXd& sup,
                  double alpha, double beta, Eigen::MatrixXd& rhs) {
  const Eigen::Index n = diag.size();
  const double gamma = -diag[0];
  diag[0] -= gamma;
  diag[n - 1] -= alpha * beta / gamma;
  // Third column: the correction vector u = (gamma, 0, ..., 0, alpha).
  Eigen::MatrixXd sys(n, 3);
  sys.leftCols(2) = rhs;
  sys.col(2).setZero();
  sys(0, 2) = gamma;
  sys(n - 1, 2) = alpha;
  solve_tridiagonal(sub, diag, sup, sys);
  const Eigen::VectorXd z = sys.col(2);
  const double denom = 1.0 + z[0] + beta * z[n - 1] / gamma;
  for (int k = 0; k < 2; ++k) {
    const double vy = sys(0, k) + beta * sys(n - 1, k) / gamma;
    rhs.col(k) = sys.col(k) - z * (vy / denom);
  }
}

// ---------------------------------------------------------------------------
// Spline systems

// Chord-length knot intervals h_i = |P_i+1 - P_i| (shared/bench/README.md).
Eigen::VectorXd chord_intervals(const std::vector<Vec2>& p) {
  const Eigen::Index m = static_cast<Eigen::Index>(p.size()) - 1;
  Eigen::VectorXd h(m);
  for (Eigen::Index i = 0; i < m; ++i) h[i] = (p[i + 1] - p[i]).norm();
  return h;
}

// Right-hand side of the C2 condition at point i between intervals h0 = h_i-1
// and h1 = h_i: 6 ((P_i+1 - P_i) / h_i - (P_i - P_i-1) / h_i-1).
Vec2 c2_rhs(const Vec2& prev, const Vec2& cur, const Vec2& next, double h0, double h1) {
  return 6.0 * ((next - cur) / h1 - (cur - prev) / h0);
}

// Second derivatives of the natural spline (Q''(u_0) = Q''(u_m) = 0, section
// 4.1) through p with knot intervals h.
std::vector<Vec2> natural_second_derivatives(const std::vector<Vec2>& p, const Eigen::VectorXd& h) {
  const Eigen::Index m = h.size();  // segments
  std::vector<Vec2> M(p.size(), Vec2::Zero());
  if (m < 2) return M;           // two points: a straight segment
  const Eigen::Index k = m - 1;  // interior unknowns M_1..M_m-1
  Eigen::VectorXd sub(k), diag(k), sup(k);
  Eigen::MatrixXd rhs(k, 2);
  for (Eigen::Index r = 0; r < k; ++r) {
    const Eigen::Index i = r + 1;
    sub[r] = h[i - 1];
    diag[r] = 2.0 * (h[i - 1] + h[i]);
    sup[r] = h[i];
    rhs.row(r) = c2_rhs(p[i - 1], p[i], p[i + 1], h[i - 1], h[i]).transpose();
  }
  solve_tridiagonal(sub, diag, sup, rhs);
  for (Eigen::Index r = 0; r < k; ++r) M[r + 1] = rhs.row(r).transpose();
  return M;
}

// Second derivatives of the periodic spline through p and back to p_0: the
// C2 condition holds at every point, indices taken modulo n. h has n entries,
// the last one the closing chord.
std::vector<Vec2> periodic_second_derivatives(const std::vector<Vec2>& p,
                                              const Eigen::VectorXd& h) {
  const Eigen::Index n = static_cast<Eigen::Index>(p.size());
  Eigen::VectorXd sub(n), diag(n), sup(n);
  Eigen::MatrixXd rhs(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index prev = (i + n - 1) % n;
    sub[i] = h[prev];
    diag[i] = 2.0 * (h[prev] + h[i]);
    sup[i] = h[i];
    rhs.row(i) = c2_rhs(p[prev], p[i], p[(i + 1) % n], h[prev], h[i]).transpose();
  }
  solve_cyclic(sub, diag, sup, h[n - 1], h[n - 1], rhs);
  std::vector<Vec2> M(p.size());
  for (Eigen::Index i = 0; i < n; ++i) M[i] = rhs.row(i).transpose();
  return M;
}

// Segment from p0 to p1 with second derivatives m0, m1 (in u) over a knot
// interval h, written in its local parameter t = (u - u_i) / h: derivatives
// in t carry a factor h per order. d closes the sum a + b + c + d = p1 so the
// segment ends exactly on its point.
CubicSegment make_segment(const Vec2& p0, const Vec2& p1, const Vec2& m0, const Vec2& m1,
                          double h) {
  const double h2 = h * h;
  CubicSegment s;
  s.a = p0;
  s.b = (p1 - p0) - h2 * (2.0 * m0 + m1) / 6.0;
  s.c = 0.5 * h2 * m0;
  s.d = (p1 - p0) - s.b - s.c;
  return s;
}

// Fills segments[index[j]] for j = 0..m-1 from the spline through the points
// of one piece (point indices `index`, m + 1 of them) with second
// derivatives M.
void store_segments(const std::vector<int>& index, const std::vector<Vec2>& p,
                    const Eigen::VectorXd& h, const std::vector<Vec2>& M,
                    std::vector<CubicSegment>& segments) {
  for (Eigen::Index j = 0; j < h.size(); ++j) {
    segments[index[j]] = make_segment(p[j], p[j + 1], M[j], M[j + 1], h[j]);
  }
}

// ---------------------------------------------------------------------------
// Pieces

std::vector<int> sorted_unique(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// Point index sequences of the natural pieces the corners split a curve into.
// Open: from end to corner to ... to end. Closed: from corner to corner,
// wrapping past n - 1 back to 0 (a single corner gives one piece that starts
// and ends there).
std::vector<std::vector<int>> natural_pieces(int n, bool closed, const std::vector<int>& corners) {
  std::vector<int> breaks;
  if (closed) {
    breaks = corners;
    breaks.push_back(corners.front() + n);
  } else {
    breaks.push_back(0);
    for (int c : corners) {
      if (c > 0 && c < n - 1) breaks.push_back(c);
    }
    breaks.push_back(n - 1);
  }
  std::vector<std::vector<int>> pieces;
  for (size_t k = 0; k + 1 < breaks.size(); ++k) {
    std::vector<int> piece;
    for (int j = breaks[k]; j <= breaks[k + 1]; ++j) piece.push_back(j % n);
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

void build_natural_piece(const Curve& c, const std::vector<int>& index,
                         std::vector<CubicSegment>& segments) {
  std::vector<Vec2> p;
  p.reserve(index.size());
  for (int i : index) p.push_back(c.points[i]);
  const Eigen::VectorXd h = chord_intervals(p);
  store_segments(index, p, h, natural_second_derivatives(p, h), segments);
}

void build_periodic(const Curve& c, std::vector<CubicSegment>& segments) {
  const int n = static_cast<int>(c.points.size());
  std::vector<Vec2> closed_points = c.points;
  closed_points.push_back(c.points.front());
  const Eigen::VectorXd h = chord_intervals(closed_points);
  std::vector<Vec2> M = periodic_second_derivatives(c.points, h);
  M.push_back(M.front());
  std::vector<int> index(n + 1);
  for (int i = 0; i <= n; ++i) index[i] = i % n;
  store_segments(index, closed_points, h, M, segments);
}

std::vector<int> pinned_points(const Curve& c) {
  std::vector<int> pinned = c.corners;
  pinned.insert(pinned.end(), c.prescribed.begin(), c.prescribed.end());
  if (!c.closed) {
    pinned.push_back(0);
    pinned.push_back(static_cast<int>(c.points.size()) - 1);
  }
  return sorted_unique(pinned);
}

// Builds a curve whose spec has passed check_curves.
Curve build_checked(const CurveSpec& spec) {
  Curve c;
  c.id = spec.id;
  c.closed = spec.closed;
  c.points = spec.points;
  c.corners = sorted_unique(spec.corners);
  c.prescribed = sorted_unique(spec.prescribed);
  c.pinned = pinned_points(c);
  const int n = static_cast<int>(c.points.size());
  c.segments.resize(c.closed ? n : n - 1);
  if (c.closed && c.corners.empty()) {
    build_periodic(c, c.segments);
  } else {
    for (const auto& piece : natural_pieces(n, c.closed, c.corners)) {
      build_natural_piece(c, piece, c.segments);
    }
  }
  c.arc_start.assign(1, 0.0);
  for (const CubicSegment& s : c.segments) c.arc_start.push_back(c.arc_start.back() + s.length());
  for (int q : c.pinned) {  // the last point of an open curve ends the last segment
    const bool last = !c.closed && q == n - 1;
    c.pins.push_back({q, last ? n - 2 : q, last ? 1.0 : 0.0, c.points[q]});
  }
  return c;
}

// ---------------------------------------------------------------------------
// Quadrature and closest point

// 8-point Gauss-Legendre rule on [t0, t1] for |Q'(t)|.
double gauss_legendre8(const CubicSegment& s, double t0, double t1) {
  static constexpr double x[4] = {0.18343464249564980494, 0.52553240991632898582,
                                  0.79666647741362673959, 0.96028985649753623168};
  static constexpr double w[4] = {0.36268378337836198297, 0.31370664587788728734,
                                  0.22238103445337447054, 0.10122853629037625915};
  const double mid = 0.5 * (t0 + t1), half = 0.5 * (t1 - t0);
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) {
    sum += w[k] * (s.d1(mid - half * x[k]).norm() + s.d1(mid + half * x[k]).norm());
  }
  return half * sum;
}

// Adaptive bisection until both halves agree with the whole: |Q'| is the root
// of a quartic, smooth unless Q' nearly vanishes, where bisection helps.
double adaptive_length(const CubicSegment& s, double t0, double t1, double whole, int depth) {
  const double mid = 0.5 * (t0 + t1);
  const double left = gauss_legendre8(s, t0, mid), right = gauss_legendre8(s, mid, t1);
  const double both = left + right;
  if (depth == 0 || std::abs(both - whole) <= 1e-13 * std::abs(both)) return both;
  return adaptive_length(s, t0, mid, left, depth - 1) +
         adaptive_length(s, mid, t1, right, depth - 1);
}

// g(t) = (Q(t) - p) . Q'(t), half the derivative of |Q(t) - p|^2.
double half_slope(const CubicSegment& s, const Vec2& p, double t) {
  return (s.eval(t) - p).dot(s.d1(t));
}

// Safeguarded Newton (Newton steps kept inside a shrinking bracket, bisection
// otherwise) for the root of g in [lo, hi], given g(lo) < 0 < g(hi).
double refine_minimum(const CubicSegment& s, const Vec2& p, double lo, double hi) {
  double t = 0.5 * (lo + hi);
  for (int it = 0; it < 60 && hi - lo > 1e-15; ++it) {
    const Vec2 r = s.eval(t) - p, q1 = s.d1(t);
    const double g = r.dot(q1);
    if (g == 0.0) return t;
    (g < 0.0 ? lo : hi) = t;
    const double dg = q1.squaredNorm() + r.dot(s.d2(t));
    double next = 0.5 * (lo + hi);
    if (dg > 0.0 && t - g / dg > lo && t - g / dg < hi) next = t - g / dg;
    if (std::abs(next - t) <= 1e-15) return next;
    t = next;
  }
  return t;
}

}  // namespace

// ---------------------------------------------------------------------------
// CubicSegment

std::array<Vec2, 4> CubicSegment::bezier() const {
  // Eq. (6).
  return {a, a + b / 3.0, a + (2.0 * b + c) / 3.0, a + b + c + d};
}

Box2 CubicSegment::bbox() const {
  // The convex hull property holds in exact arithmetic; padding by a bound
  // on the rounding error of eval() (Horner, t in [0, 1]) keeps every
  // computed point Q_i(t), endpoints included, inside R_Qi as well.
  const Vec2 pad = 8.0 * std::numeric_limits<double>::epsilon() *
                   (a.cwiseAbs() + b.cwiseAbs() + c.cwiseAbs() + d.cwiseAbs());
  Box2 box;
  for (const Vec2& u : bezier()) box.extend(u);
  box.lo -= pad;
  box.hi += pad;
  return box;
}

double CubicSegment::length(double t0, double t1) const {
  if (t0 == t1) return 0.0;
  return adaptive_length(*this, t0, t1, gauss_legendre8(*this, t0, t1), 6);
}

double CubicSegment::closest_t(const Vec2& p) const {
  // |Q(t) - p|^2 is a sextic with up to three local minima in [0, 1]: sample
  // it, refine every sampled sign change of its slope from - to +, and keep
  // the best of the refined minima and the samples (endpoints included).
  constexpr int kIntervals = 16;
  double best_t = 0.0, best_f = (eval(0.0) - p).squaredNorm();
  double prev_t = 0.0, prev_g = half_slope(*this, p, 0.0);
  auto consider = [&](double t) {
    const double f = (eval(t) - p).squaredNorm();
    if (f < best_f) best_f = f, best_t = t;
  };
  for (int k = 1; k <= kIntervals; ++k) {
    const double t = static_cast<double>(k) / kIntervals;
    const double g = half_slope(*this, p, t);
    consider(t);
    if (prev_g < 0.0 && g > 0.0) consider(refine_minimum(*this, p, prev_t, t));
    prev_t = t, prev_g = g;
  }
  return best_t;
}

// ---------------------------------------------------------------------------
// Curve

double Curve::arc(int segment, double t) const {
  if (t == 0.0) return arc_start[segment];
  return arc_start[segment] + segments[segment].length(0.0, t);
}

Box2 Curve::bbox() const {
  Box2 box;
  for (const CubicSegment& s : segments) {
    const Box2 b = s.bbox();
    box.extend(b.lo);
    box.extend(b.hi);
  }
  return box;
}

Curve build_curve(const CurveSpec& spec) {
  check_curves({spec});
  return build_checked(spec);
}

std::vector<Curve> build_curves(const std::vector<CurveSpec>& specs) {
  check_curves(specs);
  std::vector<Curve> curves;
  curves.reserve(specs.size());
  for (const CurveSpec& spec : specs) curves.push_back(build_checked(spec));
  return curves;
}

}  // namespace ralign
