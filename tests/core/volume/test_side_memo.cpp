#include <gtest/gtest.h>

#include <cmath>

#include "surface_fixtures.hpp"
#include "volume/side_memo.hpp"

using namespace ralign;
using namespace ralign::test;

namespace {

// A node walking towards a sphere, across it and back, in small and large
// steps: the memo's answer has the exact sign and never claims more
// distance than there is, on a closed surface and on an open one.
void expect_memo_agrees(const SmoothSurface& surface) {
  SideMemo memo;
  int settled = 0;
  for (int walk = 0; walk < 8; ++walk) {
    const Vec3 dir = Vec3(std::cos(walk), std::sin(walk), 0.3 * walk - 1).normalized();
    for (int k = 0; k <= 60; ++k) {
      const double r = 0.05 + 0.5 * std::abs(std::sin(0.13 * k * (walk + 1)));
      const Vec3 x = Vec3(0.5, 0.5, 0.5) + r * dir;
      const double exact = surface.signed_distance(x);
      const double memo_d = memo.distance(surface, walk, 0, x, 1e-6);
      ASSERT_EQ(memo_d < 0, exact < 0) << "walk " << walk << " step " << k;
      ASSERT_LE(std::abs(memo_d), std::abs(exact) + 1e-12);
      settled += std::abs(memo_d) < std::abs(exact) - 1e-9;
    }
  }
  if (surface.closed()) {
    EXPECT_GT(settled, 0);  // the memo did spare searches
  }
}

}  // namespace

TEST(SideMemo, AgreesWithTheExactSideOnAClosedSurface) {
  Mesh sphere = icosphere(2, 0.3);
  for (Vec3& x : sphere.nodes) x += Vec3(0.5, 0.5, 0.5);
  expect_memo_agrees(SmoothSurface(spec_of("sphere", sphere)));
}

TEST(SideMemo, QueriesAnOpenSurfaceEveryTime) {
  Mesh sphere = icosphere(2, 0.3);
  for (Vec3& x : sphere.nodes) x += Vec3(0.5, 0.5, 0.5);
  Mesh cap;  // the upper part: open
  std::vector<int> index(sphere.nodes.size(), -1);
  for (const Triangle& t : sphere.triangles) {
    if (sphere.nodes[t[0]].z() + sphere.nodes[t[1]].z() + sphere.nodes[t[2]].z() < 1.5) continue;
    Triangle c;
    for (int i = 0; i < 3; ++i) {
      if (index[t[i]] < 0) index[t[i]] = cap.num_nodes(), cap.nodes.push_back(sphere.nodes[t[i]]);
      c[i] = index[t[i]];
    }
    cap.triangles.push_back(c);
  }
  const SmoothSurface surface(spec_of("cap", cap));
  ASSERT_FALSE(surface.closed());
  expect_memo_agrees(surface);
}
