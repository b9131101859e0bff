// A bounding-volume hierarchy over axis-aligned boxes: nearest-item and
// box-overlap queries among many boxes (surface patches) in O(log n) boxes
// visited for a point near them.
#pragma once

#include <functional>
#include <vector>

#include "ralign/types.hpp"

namespace ralign {

class AabbTree {
 public:
  AabbTree() = default;
  // Item i is boxes[i]; boxes must not be empty.
  explicit AabbTree(const std::vector<Box3>& boxes);

  bool empty() const { return nodes_.empty(); }

  // Best-first search for the item nearest to p: items are visited in
  // ascending distance from p to their box, distance2(i) giving the squared
  // distance from p to item i itself, until the next box is farther than
  // the best item found. best2 is an upper bound on entry (infinity for
  // none) and the best squared distance on return. Returns the best item,
  // or -1 when none beat the bound.
  int nearest(const Vec3& p, const std::function<double(int)>& distance2, double& best2) const;

  // The items whose box intersects `box`, ascending.
  std::vector<int> overlapping(const Box3& box) const;

 private:
  struct Node {
    Box3 box;
    int left = -1, right = -1;  // children, or -1 for a leaf
    int begin = 0, end = 0;     // a leaf's items in items_[begin, end)
  };
  int build(const std::vector<Box3>& boxes, std::vector<Vec3>& centres, int begin, int end);

  std::vector<Box3> boxes_;  // the items'
  std::vector<Node> nodes_;  // the root is nodes_[0]
  std::vector<int> items_;   // item indices, grouped by leaf
};

}  // namespace ralign
