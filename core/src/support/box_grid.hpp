// A uniform grid of buckets over a set of boxes in the plane: point queries
// return the items whose box covers the point's cell. Shared by the point
// locators of the plane and of the reference surface.
#pragma once

#include <utility>
#include <vector>

#include "ralign/types.hpp"

namespace ralign {

class BoxGrid {
 public:
  BoxGrid() = default;
  // Item i of boxes gets id ids[i]; about two items a cell.
  BoxGrid(const std::vector<Box2>& boxes, const std::vector<int>& ids);

  // [begin, end) of the ids in the cell of p; empty outside the grid.
  std::pair<const int*, const int*> at(const Vec2& p) const;

 private:
  int cell_index(double v, double lo, int n) const;

  Box2 extent_;
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<int> offset_, items_;
};

}  // namespace ralign
