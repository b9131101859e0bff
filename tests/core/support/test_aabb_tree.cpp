#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/aabb_tree.hpp"

using namespace ralign;

namespace {

// Small boxes scattered deterministically in the unit cube.
std::vector<Box3> scattered(int n) {
  std::vector<Box3> boxes(n);
  for (int i = 0; i < n; ++i) {
    const Vec3 c(0.5 + 0.5 * std::sin(1.3 * i), 0.5 + 0.5 * std::cos(2.1 * i),
                 0.5 + 0.5 * std::sin(0.7 * i + 1));
    const Vec3 half = 0.02 * Vec3(1 + std::abs(std::sin(5.0 * i)), 1, 1 + (i % 3));
    boxes[i].extend(c - half);
    boxes[i].extend(c + half);
  }
  return boxes;
}

}  // namespace

TEST(AabbTree, NearestIsTheBruteForceNearest) {
  const std::vector<Box3> boxes = scattered(300);
  const AabbTree tree(boxes);
  // Items are the box centres: the nearest centre, found through the boxes.
  for (int k = 0; k < 50; ++k) {
    const Vec3 p(std::sin(3.0 * k), std::cos(1.7 * k), 0.5 + std::sin(0.3 * k));
    int visited = 0;
    double best2 = std::numeric_limits<double>::infinity();
    const int got = tree.nearest(
        p, [&](int i) { return ++visited, (boxes[i].centre() - p).squaredNorm(); }, best2);
    int want = -1;
    double want2 = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 300; ++i)
      if ((boxes[i].centre() - p).squaredNorm() < want2)
        want2 = (boxes[i].centre() - p).squaredNorm(), want = i;
    EXPECT_EQ(got, want);
    EXPECT_EQ(best2, want2);
    EXPECT_LT(visited, 100);  // pruned, not a scan
  }
  // A bound nothing beats: no item.
  double tight = 0.0;
  EXPECT_EQ(
      tree.nearest(
          Vec3(5, 5, 5), [&](int i) { return boxes[i].squared_distance(Vec3(5, 5, 5)); }, tight),
      -1);
}

TEST(AabbTree, OverlappingIsTheBruteForceSet) {
  const std::vector<Box3> boxes = scattered(200);
  const AabbTree tree(boxes);
  for (int k = 0; k < 20; ++k) {
    Box3 q;
    q.extend(Vec3(0.1 * (k % 7), 0.05 * k, 0.3));
    q.extend(Vec3(0.1 * (k % 7) + 0.25, 0.05 * k + 0.2, 0.6));
    std::vector<int> want;
    for (int i = 0; i < 200; ++i)
      if (boxes[i].intersects(q)) want.push_back(i);
    EXPECT_EQ(tree.overlapping(q), want);
  }
}
