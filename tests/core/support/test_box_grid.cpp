#include <gtest/gtest.h>

#include <algorithm>

#include "ralign/aligner.hpp"
#include "support/box_grid.hpp"

using namespace ralign;

namespace {

Box2 box(double x0, double y0, double x1, double y1) {
  Box2 b;
  b.extend(Vec2(x0, y0));
  b.extend(Vec2(x1, y1));
  return b;
}

// The ids of the cell of p: candidates, among them every box that holds p.
std::vector<int> ids_at(const BoxGrid& grid, double x, double y) {
  const auto [b, e] = grid.at(Vec2(x, y));
  return std::vector<int>(b, e);
}

bool has(const std::vector<int>& ids, int id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

}  // namespace

TEST(BoxGrid, TheCellOfAPointHoldsItsBoxes) {
  std::vector<Box2> boxes;
  std::vector<int> ids;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      boxes.push_back(box(i, j, i + 1, j + 1));
      ids.push_back(10 * i + j);
    }
  const BoxGrid grid(boxes, ids);
  EXPECT_TRUE(has(ids_at(grid, 0.5, 0.5), 0));
  EXPECT_TRUE(has(ids_at(grid, 7.5, 2.5), 72));
  EXPECT_LT(ids_at(grid, 7.5, 2.5).size(), 20u);  // a few candidates, not all
  EXPECT_TRUE(ids_at(grid, 11, 5).empty());       // outside
}

// Found by fuzzing the readers (issue 13), under UndefinedBehaviorSanitizer:
// two triangles 1e-12 high, 1e12 apart, asked for 1e12 cells in a row (an
// int overflow, or a bucket table too big to allocate). The cells now
// number about twice the boxes at most.
TEST(BoxGrid, AThinSpreadOfBoxes) {
  const BoxGrid grid({box(0, 0, 1, 1e-12), box(1e12, 0, 1e12 + 1, 1e-12)}, {0, 1});
  EXPECT_TRUE(has(ids_at(grid, 1e12 + 0.5, 5e-13), 1));
  EXPECT_TRUE(has(ids_at(grid, 0.5, 5e-13), 0));

  Mesh m;
  m.nodes = {Vec3(0, 0, 0),    Vec3(1, 0, 0),        Vec3(0, 1e-12, 0),
             Vec3(1e12, 0, 0), Vec3(1e12 + 1, 0, 0), Vec3(1e12, 1e-12, 0)};
  m.triangles = {{0, 1, 2}, {3, 4, 5}};
  ASSERT_TRUE(check_mesh(m).empty());
  Aligner al(m);  // builds the point locator's grid over the two
  EXPECT_EQ(al.reference().num_triangles(), 2);
}
