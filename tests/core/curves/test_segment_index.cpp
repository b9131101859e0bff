// SegmentIndex (the R_q ∩ R_Qi candidate test of section 4.2) against a
// brute-force scan of every segment box.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

#include "curves/segment_index.hpp"

namespace ralign {
namespace {

const double kPi = std::acos(-1.0);

CurveSpec named(std::string id, std::vector<Vec2> points, bool closed) {
  CurveSpec c;
  c.id = std::move(id);
  c.points = std::move(points);
  c.closed = closed;
  return c;
}

// An open spiral of n points: segments of varied size and direction.
std::vector<Vec2> spiral(int n, Vec2 centre, double turns) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / n, a = 2 * kPi * turns * s;
    p.push_back(centre + (0.1 + s) * Vec2(std::cos(a), std::sin(a)));
  }
  return p;
}

std::vector<Vec2> circle(int n, Vec2 centre, double r) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    p.push_back(centre + r * Vec2(std::cos(a), std::sin(a)));
  }
  return p;
}

std::vector<SegmentRef> brute_force(const std::vector<Curve>& curves, const Box2& box) {
  std::vector<SegmentRef> out;
  for (int c = 0; c < static_cast<int>(curves.size()); ++c) {
    for (int s = 0; s < curves[c].num_segments(); ++s) {
      if (curves[c].segments[s].bbox().intersects(box)) out.push_back({c, s});
    }
  }
  return out;
}

Box2 box_around(const Vec2& centre, double half_w, double half_h) {
  Box2 b;
  b.extend(centre - Vec2(half_w, half_h));
  b.extend(centre + Vec2(half_w, half_h));
  return b;
}

// Random boxes of sizes from a point to most of the extent, some outside it.
void expect_matches_brute_force(const std::vector<Curve>& curves, int trials, unsigned seed) {
  const SegmentIndex index(curves);
  Box2 extent;
  for (const Curve& c : curves) {
    extent.extend(c.bbox().lo);
    extent.extend(c.bbox().hi);
  }
  const Vec2 size = extent.hi - extent.lo;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.2, 1.2), log_size(-4.0, 0.0);
  std::vector<SegmentRef> got;
  for (int trial = 0; trial < trials; ++trial) {
    const Vec2 centre = extent.lo + Vec2(u(rng) * size.x(), u(rng) * size.y());
    const double w = std::pow(10.0, log_size(rng)) * size.maxCoeff();
    const double h = std::pow(10.0, log_size(rng)) * size.maxCoeff();
    const Box2 box = box_around(centre, trial % 10 == 0 ? 0.0 : w, h);
    index.query(box, got);
    ASSERT_EQ(got, brute_force(curves, box)) << "trial " << trial;
  }
}

TEST(SegmentIndex, MatchesBruteForceOnOneLongCurve) {
  const std::vector<Curve> curves = build_curves({named("spiral", spiral(1500, {0, 0}, 7), false)});
  expect_matches_brute_force(curves, 3000, 1);
}

TEST(SegmentIndex, MatchesBruteForceOnSeveralCurves) {
  const std::vector<Curve> curves = build_curves({
      named("a", spiral(400, {0, 0}, 3), false),
      named("b", circle(100, {0.5, 0.2}, 0.7), true),  // crosses a
      named("c", circle(7, {3, -1}, 0.3), true),       // far away, few large segments
      named("d", {{-2, 2}, {4, 2}}, false),            // one long straight segment
  });
  expect_matches_brute_force(curves, 3000, 2);
}

TEST(SegmentIndex, HandlesDegenerateExtent) {
  // A horizontal line: the extent has zero height.
  std::vector<Vec2> p;
  for (int i = 0; i < 50; ++i) p.push_back({0.1 * i, 1.0});
  const std::vector<Curve> curves = build_curves({named("flat", p, false)});
  expect_matches_brute_force(curves, 500, 3);
}

TEST(SegmentIndex, EdgeCaseBoxes) {
  const std::vector<Curve> curves = build_curves({named("s", spiral(200, {0, 0}, 2), false)});
  const SegmentIndex index(curves);
  EXPECT_FALSE(index.empty());
  EXPECT_EQ(index.size(), 199);
  std::vector<SegmentRef> got = {{9, 9}};
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();

  Box2 all;
  all.extend({-inf, -inf});
  all.extend({inf, inf});
  index.query(all, got);
  EXPECT_EQ(got, brute_force(curves, all));
  EXPECT_EQ(got.size(), 199u);

  index.query(box_around({10, 10}, 0.5, 0.5), got);  // outside the extent
  EXPECT_TRUE(got.empty());
  got = {{9, 9}};
  index.query(Box2{}, got);  // the empty box
  EXPECT_TRUE(got.empty());
  got = {{9, 9}};
  index.query(box_around({nan, 0}, 0.1, 0.1), got);
  EXPECT_TRUE(got.empty());

  // A curve point: its two segments (the boxes are closed).
  const Vec2 p = curves[0].points[50];
  Box2 point;
  point.extend(p);
  index.query(point, got);
  EXPECT_EQ(got, brute_force(curves, point));
  EXPECT_GE(got.size(), 2u);
}

TEST(SegmentIndex, EmptyIndex) {
  const SegmentIndex none;
  EXPECT_TRUE(none.empty());
  std::vector<SegmentRef> got = {{0, 0}};
  none.query(box_around({0, 0}, 1, 1), got);
  EXPECT_TRUE(got.empty());
  const SegmentIndex from_nothing(std::vector<Curve>{});
  from_nothing.query(box_around({0, 0}, 1, 1), got);
  EXPECT_TRUE(got.empty());
}

// Cost of a query the size of a node's neighbourhood R_q: a closed curve of
// 1000 segments in a unit box, meshed at h = 0.025 (the NACA grid spacing).
TEST(SegmentIndex, QueryCost) {
  const std::vector<Curve> curves = build_curves({named("ring", circle(1000, {0, 0}, 0.4), true)});
  const SegmentIndex index(curves);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<Box2> boxes;
  for (int i = 0; i < 4096; ++i) boxes.push_back(box_around({u(rng), u(rng)}, 0.025, 0.025));
  std::vector<SegmentRef> got;
  long hits = 0;
  const int rounds = 100;
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < rounds; ++r) {
    for (const Box2& b : boxes) {
      index.query(b, got);
      hits += static_cast<long>(got.size());
    }
  }
  const double ns =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() /
      (rounds * boxes.size());
  // The scan the index replaces, for comparison.
  long scanned = 0;
  const auto scan_start = std::chrono::steady_clock::now();
  for (const Box2& b : boxes) scanned += static_cast<long>(brute_force(curves, b).size());
  const double scan_ns =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - scan_start)
          .count() /
      boxes.size();
  std::cout << "[ SegmentIndex ] 1000 segments, R_q of 2h = 0.05: " << ns << " ns/query, "
            << static_cast<double>(hits) / (rounds * boxes.size()) << " hits/query (scan of all "
            << "boxes: " << scan_ns << " ns/query)\n";
  EXPECT_EQ(hits, rounds * scanned);
}

}  // namespace
}  // namespace ralign
