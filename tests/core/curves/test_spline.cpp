// Splines of section 4.1 and their Bezier segments (eq. 6), against the
// convention of shared/bench/README.md.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "ralign/errors.hpp"
#include "ralign/spline.hpp"

namespace ralign {
namespace {

const double kPi = std::acos(-1.0);

CurveSpec make_spec(std::vector<Vec2> points, bool closed, std::vector<int> corners = {},
                    std::vector<int> prescribed = {}) {
  CurveSpec c;
  c.id = "c";
  c.points = std::move(points);
  c.closed = closed;
  c.corners = std::move(corners);
  c.prescribed = std::move(prescribed);
  return c;
}

// The NACA0012 points of shared/bench/naca0012/naca0012_aoa0.json.
std::vector<Vec2> naca0012_points() {
  return {{1, 0},
          {0.992403876506, 0.00109867593},
          {0.969846310393, 0.004298740524},
          {0.933012701892, 0.009331508506},
          {0.883022221559, 0.015804389011},
          {0.821393804843, 0.023257475843},
          {0.75, 0.03120439043},
          {0.671010071663, 0.039144584586},
          {0.586824088833, 0.046552106894},
          {0.5, 0.052861502001},
          {0.413175911167, 0.05747650625},
          {0.328989928337, 0.059817975808},
          {0.25, 0.0594075},
          {0.178606195157, 0.055961564221},
          {0.116977778441, 0.049458621969},
          {0.066987298108, 0.040145167884},
          {0.030153689607, 0.028466878529},
          {0.007596123494, 0.014939559014},
          {0, 0},
          {0.007596123494, -0.014939559014},
          {0.030153689607, -0.028466878529},
          {0.066987298108, -0.040145167884},
          {0.116977778441, -0.049458621969},
          {0.178606195157, -0.055961564221},
          {0.25, -0.0594075},
          {0.328989928337, -0.059817975808},
          {0.413175911167, -0.05747650625},
          {0.5, -0.052861502001},
          {0.586824088833, -0.046552106894},
          {0.671010071663, -0.039144584586},
          {0.75, -0.03120439043},
          {0.821393804843, -0.023257475843},
          {0.883022221559, -0.015804389011},
          {0.933012701892, -0.009331508506},
          {0.969846310393, -0.004298740524},
          {0.992403876506, -0.00109867593}};
}

// An irregular open polyline: uneven spacing exercises the chord-length knots.
std::vector<Vec2> wavy_points(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> step(0.2, 1.5), wobble(-0.7, 0.7);
  std::vector<Vec2> p;
  double x = 0;
  for (int i = 0; i < n; ++i, x += step(rng)) p.push_back({x, std::sin(x) + wobble(rng)});
  return p;
}

std::vector<Vec2> circle_points(int n, double radius = 1.0) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    p.push_back({radius * std::cos(a), radius * std::sin(a)});
  }
  return p;
}

// Knot interval of segment i: the chord to the next point.
double h(const Curve& c, int i) {
  return (c.points[(i + 1) % c.points.size()] - c.points[i]).norm();
}

// Derivatives with respect to the chord-length parameter u at the start and
// end of segment i (local derivatives carry a factor h per order).
Vec2 du_end(const Curve& c, int i, int order) {
  const CubicSegment& s = c.segments[i];
  return order == 1 ? Vec2(s.d1(1) / h(c, i)) : Vec2(s.d2(1) / (h(c, i) * h(c, i)));
}
Vec2 du_start(const Curve& c, int i, int order) {
  const CubicSegment& s = c.segments[i];
  return order == 1 ? Vec2(s.d1(0) / h(c, i)) : Vec2(s.d2(0) / (h(c, i) * h(c, i)));
}

// Relative difference, scaled by the larger magnitude (or 1).
double rel_diff(const Vec2& a, const Vec2& b) {
  return (a - b).norm() / std::max({1.0, a.norm(), b.norm()});
}

void expect_interpolates(const Curve& c) {
  const int n = static_cast<int>(c.points.size());
  for (int i = 0; i < c.num_segments(); ++i) {
    EXPECT_LT((c.segments[i].eval(0) - c.points[i]).norm(), 1e-12) << "segment " << i;
    EXPECT_LT((c.segments[i].eval(1) - c.points[(i + 1) % n]).norm(), 1e-12) << "segment " << i;
  }
}

// C1 and C2 (in u) where segment `before` ends and segment `after` starts.
void expect_c2_at(const Curve& c, int before, int after) {
  EXPECT_LT(rel_diff(du_end(c, before, 1), du_start(c, after, 1)), 1e-9) << "C1 at " << after;
  EXPECT_LT(rel_diff(du_end(c, before, 2), du_start(c, after, 2)), 1e-8) << "C2 at " << after;
}

void expect_natural_start(const Curve& c, int segment) {
  EXPECT_LT(c.segments[segment].d2(0).norm(), 1e-10) << "Q'' at start of " << segment;
}
void expect_natural_end(const Curve& c, int segment) {
  EXPECT_LT(c.segments[segment].d2(1).norm(), 1e-10) << "Q'' at end of " << segment;
}

// c is a single natural spline of `segments` segments: it interpolates its points, is
// natural at both ends and C2 at every inner knot.
void expect_one_natural_piece(const Curve& c, int segments) {
  ASSERT_EQ(c.num_segments(), segments);
  expect_interpolates(c);
  expect_natural_start(c, 0);
  expect_natural_end(c, segments - 1);
  for (int i = 1; i < segments; ++i) expect_c2_at(c, i - 1, i);
}

// Point p of the segment by de Casteljau on its control points.
Vec2 de_casteljau(std::array<Vec2, 4> u, double t) {
  for (int level = 3; level > 0; --level) {
    for (int j = 0; j < level; ++j) u[j] = (1 - t) * u[j] + t * u[j + 1];
  }
  return u[0];
}

// Length of the chord polyline through `steps` samples: converges as 1/steps^2.
double polyline_length(const CubicSegment& s, double t0, double t1, int steps) {
  double len = 0;
  for (int k = 0; k < steps; ++k) {
    len += (s.eval(t0 + (t1 - t0) * (k + 1) / steps) - s.eval(t0 + (t1 - t0) * k / steps)).norm();
  }
  return len;
}

// ---------------------------------------------------------------------------

TEST(Spline, OpenCurveIsNaturalAndC2) {
  expect_one_natural_piece(build_curve(make_spec(wavy_points(12, 1), false)), 11);
}

TEST(Spline, ThreePointOpenCurveMatchesHandSolution) {
  // Knots 0, 1, 3 (chords 1 and 2): natural spline with one unknown M1,
  // 2 (1 + 2) M1 = 6 ((P2 - P1) / 2 - (P1 - P0) / 1).
  const std::vector<Vec2> p = {{0, 0}, {1, 0}, {1, 2}};
  const Curve c = build_curve(make_spec(p, false));
  const Vec2 m1 = (6.0 * ((p[2] - p[1]) / 2.0 - (p[1] - p[0]))) / 6.0;
  EXPECT_LT((c.segments[0].d2(1) - m1).norm(), 1e-14);        // h0 = 1
  EXPECT_LT((c.segments[1].d2(0) / 4.0 - m1).norm(), 1e-14);  // h1 = 2
}

TEST(Spline, TwoPointsMakeAStraightSegment) {
  const Curve c = build_curve(make_spec({{1, 2}, {4, 6}}, false));
  ASSERT_EQ(c.num_segments(), 1);
  const CubicSegment& s = c.segments[0];
  for (double t : {0.0, 0.2, 0.5, 0.9, 1.0}) {
    EXPECT_LT((s.d1(t) - Vec2(3, 4)).norm(), 1e-14);
    EXPECT_NEAR(s.d1(t).norm(), 5.0, 1e-14);
    EXPECT_LT(s.d2(t).norm(), 1e-14);
    EXPECT_LT((s.eval(t) - Vec2(1 + 3 * t, 2 + 4 * t)).norm(), 1e-14);
  }
  EXPECT_NEAR(c.length(), 5.0, 1e-13);
}

TEST(Spline, CollinearEvenlySpacedPointsGiveALine) {
  const Curve c = build_curve(make_spec({{0, 0}, {1, 1}, {2, 2}, {3, 3}}, false));
  for (const CubicSegment& s : c.segments) {
    EXPECT_LT(s.c.norm() + s.d.norm(), 1e-14);
  }
  EXPECT_NEAR(c.length(), 3 * std::sqrt(2.0), 1e-13);
}

TEST(Spline, ClosedCurveIsPeriodicC2EverywhereIncludingTheWrap) {
  std::vector<Vec2> p = circle_points(9, 2.0);
  p[3] *= 1.3;  // irregular, so periodicity is not a symmetry accident
  p[5] += Vec2(0.2, -0.1);
  const Curve c = build_curve(make_spec(p, true));
  ASSERT_EQ(c.num_segments(), 9);
  expect_interpolates(c);
  for (int i = 0; i < 9; ++i) expect_c2_at(c, (i + 8) % 9, i);
}

TEST(Spline, ClosedThreePointCurve) {
  const Curve c = build_curve(make_spec({{0, 0}, {2, 0}, {0, 1}}, true));
  ASSERT_EQ(c.num_segments(), 3);
  expect_interpolates(c);
  for (int i = 0; i < 3; ++i) expect_c2_at(c, (i + 2) % 3, i);
}

TEST(Spline, CornersOnOpenCurveSplitIntoNaturalPieces) {
  const Curve c = build_curve(make_spec(wavy_points(15, 2), false, {9, 4}));
  ASSERT_EQ(c.num_segments(), 14);
  expect_interpolates(c);
  for (int k : {4, 9}) {
    expect_natural_end(c, k - 1);
    expect_natural_start(c, k);
    // Only C0: the tangent jumps at the corner.
    EXPECT_GT(rel_diff(du_end(c, k - 1, 1), du_start(c, k, 1)), 1e-3) << "corner " << k;
  }
  expect_natural_start(c, 0);
  expect_natural_end(c, 13);
  for (int i = 1; i < 14; ++i) {
    if (i != 4 && i != 9) expect_c2_at(c, i - 1, i);
  }
  EXPECT_EQ(c.corners, (std::vector<int>{4, 9}));
  EXPECT_EQ(c.pinned, (std::vector<int>{0, 4, 9, 14}));
}

TEST(Spline, CornersAtOpenEndsAreHarmless) {
  const std::vector<Vec2> p = wavy_points(8, 3);
  const Curve plain = build_curve(make_spec(p, false));
  const Curve cornered = build_curve(make_spec(p, false, {0, 7}));
  for (int i = 0; i < plain.num_segments(); ++i) {
    EXPECT_EQ(plain.segments[i].b, cornered.segments[i].b);
    EXPECT_EQ(plain.segments[i].c, cornered.segments[i].c);
  }
  EXPECT_EQ(cornered.pinned, (std::vector<int>{0, 7}));
}

TEST(Spline, AdjacentCornersMakeStraightPieces) {
  // Every point of a closed square a corner: four two-point pieces.
  const Curve square = build_curve(make_spec({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true, {0, 1, 2, 3}));
  ASSERT_EQ(square.num_segments(), 4);
  for (const CubicSegment& s : square.segments) EXPECT_LT(s.c.norm() + s.d.norm(), 1e-15);
  EXPECT_NEAR(square.length(), 4.0, 1e-13);
  // On an open curve: 0..2 natural, 2..3 straight, 3..5 natural.
  const Curve open = build_curve(make_spec(wavy_points(6, 9), false, {2, 3}));
  expect_interpolates(open);
  EXPECT_LT(open.segments[2].c.norm() + open.segments[2].d.norm(), 1e-14);
  expect_c2_at(open, 0, 1);
  expect_c2_at(open, 3, 4);
  expect_natural_end(open, 1);
  expect_natural_start(open, 3);
}

TEST(Spline, ClosedCurveWithOneCornerIsOneNaturalPieceAroundIt) {
  // corners [0] on n points: the natural piece 0, 1, ..., n-1, 0.
  expect_one_natural_piece(build_curve(make_spec(circle_points(10), true, {0})), 10);
}

TEST(Spline, ClosedCurveCornersWrapAround) {
  // corners [0, 18] on the 36 NACA points: pieces 0..18 and 18..35, 0.
  const Curve c = build_curve(make_spec(naca0012_points(), true, {18, 0}));
  ASSERT_EQ(c.num_segments(), 36);
  expect_interpolates(c);
  for (int k : {0, 18}) {
    expect_natural_end(c, (k + 35) % 36);
    expect_natural_start(c, k);
  }
  for (int i = 0; i < 36; ++i) {
    if (i != 0 && i != 18) expect_c2_at(c, (i + 35) % 36, i);
  }
  EXPECT_EQ(c.pinned, (std::vector<int>{0, 18}));
}

TEST(Spline, Naca0012Document) {
  const Curve c = build_curve(make_spec(naca0012_points(), true, {0}, {18}));
  ASSERT_EQ(c.num_segments(), 36);
  EXPECT_EQ(c.pinned, (std::vector<int>{0, 18}));
  EXPECT_EQ(c.corners, (std::vector<int>{0}));
  EXPECT_EQ(c.prescribed, (std::vector<int>{18}));
  EXPECT_GT(c.length(), 2.0);
  EXPECT_LT(c.length(), 2.1);
  expect_interpolates(c);
  // The trailing edge is sharp: upper and lower tangents differ.
  EXPECT_GT(rel_diff(du_end(c, 35, 1).normalized(), du_start(c, 0, 1).normalized()), 0.05);
  // The leading edge is smooth (C2 there: prescribed is not a corner).
  expect_c2_at(c, 17, 18);
  // Symmetric profile: half the length on each side.
  EXPECT_NEAR(c.arc_start[18], 0.5 * c.length(), 1e-10);
}

TEST(Spline, SmoothNaca0012IsPeriodic) {
  const Curve c = build_curve(make_spec(naca0012_points(), true, {}, {0, 18}));
  EXPECT_EQ(c.pinned, (std::vector<int>{0, 18}));
  for (int i = 0; i < 36; ++i) expect_c2_at(c, (i + 35) % 36, i);
  EXPECT_GT(c.length(), 2.0);
  EXPECT_LT(c.length(), 2.1);
}

TEST(Spline, IndicesAreStoredSortedUnique) {
  const Curve c = build_curve(make_spec(wavy_points(10, 4), false, {6, 3, 6}, {8, 2, 8, 3}));
  EXPECT_EQ(c.corners, (std::vector<int>{3, 6}));
  EXPECT_EQ(c.prescribed, (std::vector<int>{2, 3, 8}));
  EXPECT_EQ(c.pinned, (std::vector<int>{0, 2, 3, 6, 8, 9}));
  const Curve closed = build_curve(make_spec(circle_points(6), true));
  EXPECT_TRUE(closed.pinned.empty());
}

TEST(Spline, BezierControlPointsReproduceTheSegment) {
  const Curve c = build_curve(make_spec(wavy_points(8, 5), false));
  for (const CubicSegment& s : c.segments) {
    const std::array<Vec2, 4> u = s.bezier();
    EXPECT_EQ(u[0], s.eval(0));
    EXPECT_LT((u[3] - s.eval(1)).norm(), 1e-14);
    for (double t : {0.0, 0.1, 0.33, 0.5, 0.77, 1.0}) {
      EXPECT_LT((de_casteljau(u, t) - s.eval(t)).norm(), 1e-13) << "t " << t;
    }
    const Box2 box = s.bbox();
    for (int k = 0; k <= 100; ++k) {
      const Vec2 q = s.eval(k / 100.0);
      EXPECT_TRUE(box.contains(q)) << q.transpose();
    }
  }
  const Box2 all = c.bbox();
  for (const Vec2& p : c.points) EXPECT_TRUE(all.contains(p));
}

TEST(Spline, ArcLengthOfAStraightSegment) {
  const Curve c = build_curve(make_spec({{0, 0}, {3, 4}}, false));
  const CubicSegment& s = c.segments[0];
  EXPECT_NEAR(s.length(), 5.0, 1e-13);
  EXPECT_NEAR(s.length(0.25, 0.75), 2.5, 1e-13);
  EXPECT_NEAR(s.length(0.75, 0.25), -2.5, 1e-13);
  EXPECT_EQ(s.length(0.4, 0.4), 0.0);
  EXPECT_NEAR(c.arc(0, 0.5), 2.5, 1e-13);
}

TEST(Spline, PeriodicSplineThroughTheUnitCircle) {
  const Curve c = build_curve(make_spec(circle_points(64), true));
  EXPECT_NEAR(c.length(), 2 * kPi, 1e-4);
  for (const CubicSegment& s : c.segments) {
    for (int k = 0; k <= 10; ++k) EXPECT_NEAR(s.eval(k / 10.0).norm(), 1.0, 1e-5);
  }
}

TEST(Spline, ArcLengthIsAccurateOnCurvedSegments) {
  const Curve c = build_curve(make_spec(wavy_points(20, 6), false));
  for (const CubicSegment& s : c.segments) {
    // Chord polylines converge as N^-2; Richardson extrapolation of N = 2^14
    // and 2^15 leaves an O(N^-4) error, far below 1e-10.
    const double coarse = polyline_length(s, 0, 1, 1 << 14);
    const double fine = polyline_length(s, 0, 1, 1 << 15);
    const double reference = (4 * fine - coarse) / 3;
    EXPECT_NEAR(s.length(), reference, 1e-10 * reference);
    EXPECT_NEAR(s.length(0, 0.3) + s.length(0.3, 1), s.length(), 1e-12 * reference);
  }
}

TEST(Spline, ArcCoordinate) {
  const Curve c = build_curve(make_spec(wavy_points(10, 7), false));
  ASSERT_EQ(c.arc_start.size(), 10u);
  EXPECT_EQ(c.arc_start[0], 0.0);
  double prev = -1;
  for (int i = 0; i < c.num_segments(); ++i) {
    EXPECT_EQ(c.arc(i, 0), c.arc_start[i]);
    EXPECT_NEAR(c.arc(i, 1), c.arc_start[i + 1], 1e-12);
    for (double t : {0.0, 0.25, 0.5, 0.75}) {
      EXPECT_GT(c.arc(i, t), prev);
      prev = c.arc(i, t);
    }
  }
  EXPECT_EQ(c.arc(c.num_segments(), 0), c.length());
}

TEST(Spline, ClosestTOnAStraightSegment) {
  const Curve c = build_curve(make_spec({{0, 0}, {2, 0}}, false));
  const CubicSegment& s = c.segments[0];
  EXPECT_NEAR(s.closest_t({0.6, 1.0}), 0.3, 1e-12);
  EXPECT_NEAR(s.closest_t({1.0, -3.0}), 0.5, 1e-12);
  EXPECT_EQ(s.closest_t({-1.0, 0.5}), 0.0);
  EXPECT_EQ(s.closest_t({3.0, -1.0}), 1.0);
  EXPECT_NEAR(s.closest_t({1.234, 0.0}), 0.617, 1e-12);
}

TEST(Spline, ClosestTOnACircularArc) {
  // On a near-circle, the closest point to p lies along the ray through p.
  const Curve c = build_curve(make_spec(circle_points(16), true));
  const CubicSegment& s = c.segments[2];
  for (double t : {0.1, 0.5, 0.9}) {
    const Vec2 q = s.eval(t);
    for (double scale : {0.5, 1.5, 3.0}) EXPECT_NEAR(s.closest_t(scale * q), t, 1e-3);
    EXPECT_NEAR(s.closest_t(q), t, 1e-12);  // a point of the curve
  }
}

TEST(Spline, ClosestTIsTheGlobalMinimum) {
  // An S-shaped segment, points all around: compare with dense sampling.
  CubicSegment s;
  s.a = {0, 0};
  s.b = {1, 3};
  s.c = {0, -9};
  s.d = {0, 6};
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> x(-0.5, 1.5), y(-0.5, 1.5);
  for (int trial = 0; trial < 200; ++trial) {
    const Vec2 p(x(rng), y(rng));
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 20000; ++k) best = std::min(best, (s.eval(k / 20000.0) - p).squaredNorm());
    const double t = s.closest_t(p);
    ASSERT_GE(t, 0.0);
    ASSERT_LE(t, 1.0);
    EXPECT_LE((s.eval(t) - p).squaredNorm(), best + 1e-14) << p.transpose();
  }
}

TEST(Spline, BuildRefusesBadInput) {
  EXPECT_THROW(build_curve(make_spec({{0, 0}}, false)), CurveError);
  EXPECT_THROW(build_curve(make_spec({{0, 0}, {0, 0}, {1, 0}}, false)), CurveError);
  CurveSpec a = make_spec({{0, 0}, {1, 0}}, false);
  EXPECT_THROW(build_curves({a, a}), CurveError);  // duplicate id "c"
  CurveSpec b = a;
  b.id = "d";
  const std::vector<Curve> curves = build_curves({a, b});
  ASSERT_EQ(curves.size(), 2u);
  EXPECT_EQ(curves[1].id, "d");
}

}  // namespace
}  // namespace ralign
