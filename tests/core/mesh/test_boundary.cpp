// The boundary loops boundary nodes move along.
#include <gtest/gtest.h>

#include <cmath>

#include "mesh/boundary.hpp"
#include "ralign/demo_cases.hpp"

using namespace ralign;

TEST(Boundary, AGridHasOneLoopWithFourCorners) {
  const Mesh m = triangulated_grid(4, 3, 0, 2, 0, 1);
  const Boundary b(m, build_topology(m), 30);
  ASSERT_EQ(b.num_loops(), 1);
  EXPECT_NEAR(b.length(0), 6.0, 1e-12);
  int corners = 0;
  for (int v = 0; v < m.num_nodes(); ++v) corners += b.is_corner(v);
  EXPECT_EQ(corners, 4);
  EXPECT_EQ(b.loop_of(6), -1);  // an interior node
  // Walking the loop from a side node comes back to it.
  int v = 1, steps = 0;
  do {
    v = b.next(v);
    ++steps;
  } while (v != 1 && steps < 100);
  EXPECT_EQ(steps, 14);
  EXPECT_EQ(b.prev(b.next(1)), 1);
}

TEST(Boundary, PointsAndArcsAgree) {
  const Mesh m = triangulated_grid(4, 4, 0, 1, 0, 1);
  const Boundary b(m, build_topology(m), 30);
  const int v = 2;  // (0.5, 0) on the bottom side
  const double s = b.reference_arc(v);
  EXPECT_EQ(b.point(0, s), m.xy(v));
  const Vec2 x = b.point(0, s + 0.1);  // moved along the side
  EXPECT_NEAR(x.y(), 0.0, 1e-15);
  EXPECT_NEAR(b.locate(v, x), s + 0.1, 1e-12);
  EXPECT_EQ(b.point(0, s + b.length(0)), b.point(0, s));  // it wraps
  // Round the corner (1, 0): the pieces from the bottom side to the right.
  const std::vector<BoundaryPiece> p = b.pieces(0, s, s + 0.75);
  ASSERT_EQ(p.size(), 2u);  // the bottom side's two edges merged, then the right side
  EXPECT_NEAR(p[0].s1 - p[0].s0, 0.5, 1e-12);
  EXPECT_NEAR(p[1].direction.dot(Vec2(0, 1)), 1.0, 1e-12);
}

// An annulus: two loops, both curved walls (64-gons turn 5.6 degrees a
// vertex: no corner), the hole's loop turning the other way.
TEST(Boundary, CurvedWallsHaveNoCorners) {
  const Mesh m = annulus_mesh({0, 0}, 0.5, 1.0, 6, 64);
  const Boundary b(m, build_topology(m), 30);
  ASSERT_EQ(b.num_loops(), 2);
  for (int v = 0; v < m.num_nodes(); ++v) EXPECT_FALSE(b.is_corner(v)) << v;
  const double inner = 64 * 2 * 0.5 * std::sin(M_PI / 64);
  EXPECT_NEAR(std::min(b.length(0), b.length(1)), inner, 1e-12);
  // The nearest boundary point of a point just off the outer polygon.
  const BoundaryPoint q = b.nearest(Vec2(1.001, 0.01));
  ASSERT_GE(q.loop, 0);
  const double a = M_PI / 64;  // the chord from angle 0 to 2a is cos(a) from the centre
  EXPECT_NEAR(q.distance, 1.001 * std::cos(a) + 0.01 * std::sin(a) - std::cos(a), 1e-12);
  EXPECT_NEAR((b.point(q.loop, q.s) - q.x).norm(), 0.0, 1e-12);
  // Far from every edge nothing is near.
  EXPECT_FALSE(std::isfinite(b.nearest(Vec2(5, 5)).distance));
}
