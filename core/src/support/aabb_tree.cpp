#include "support/aabb_tree.hpp"

#include <algorithm>
#include <queue>
#include <utility>

namespace ralign {
namespace {

constexpr int kLeafSize = 4;

}  // namespace

AabbTree::AabbTree(const std::vector<Box3>& boxes) : boxes_(boxes) {
  if (boxes.empty()) return;
  items_.resize(boxes.size());
  std::vector<Vec3> centres(boxes.size());
  for (size_t i = 0; i < boxes.size(); ++i) {
    items_[i] = static_cast<int>(i);
    centres[i] = boxes[i].centre();
  }
  nodes_.reserve(2 * boxes.size() / kLeafSize + 1);
  build(boxes, centres, 0, static_cast<int>(boxes.size()));
}

// Splits at the median of the box centres along the axis where they spread
// most: balanced, so a query descends O(log n) levels.
int AabbTree::build(const std::vector<Box3>& boxes, std::vector<Vec3>& centres, int begin,
                    int end) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Box3 box, spread;
  for (int i = begin; i < end; ++i) {
    box.extend(boxes[items_[i]]);
    spread.extend(centres[items_[i]]);
  }
  nodes_[id].box = box;
  if (end - begin <= kLeafSize) {
    nodes_[id].begin = begin;
    nodes_[id].end = end;
    return id;
  }
  int axis = 0;
  (spread.hi - spread.lo).maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(items_.begin() + begin, items_.begin() + mid, items_.begin() + end,
                   [&](int a, int b) {
                     const double ca = centres[a][axis], cb = centres[b][axis];
                     return ca != cb ? ca < cb : a < b;
                   });
  const int left = build(boxes, centres, begin, mid);
  const int right = build(boxes, centres, mid, end);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

int AabbTree::nearest(const Vec3& p, const std::function<double(int)>& distance2,
                      double& best2) const {
  if (nodes_.empty()) return -1;
  using Entry = std::pair<double, int>;  // (box distance^2, node)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  queue.emplace(nodes_[0].box.squared_distance(p), 0);
  int best = -1;
  while (!queue.empty()) {
    const auto [d2, id] = queue.top();
    queue.pop();
    if (d2 > best2) break;
    const Node& n = nodes_[id];
    if (n.left < 0) {
      for (int i = n.begin; i < n.end; ++i) {
        const int item = items_[i];
        if (boxes_[item].squared_distance(p) > best2) continue;
        const double e2 = distance2(item);
        if (e2 < best2) best2 = e2, best = item;
      }
      continue;
    }
    for (int child : {n.left, n.right}) {
      const double c2 = nodes_[child].box.squared_distance(p);
      if (c2 <= best2) queue.emplace(c2, child);
    }
  }
  return best;
}

std::vector<int> AabbTree::overlapping(const Box3& box) const {
  std::vector<int> out;
  if (nodes_.empty()) return out;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const Node& n = nodes_[stack.back()];
    stack.pop_back();
    if (!n.box.intersects(box)) continue;
    if (n.left >= 0) {
      stack.push_back(n.left);
      stack.push_back(n.right);
      continue;
    }
    for (int i = n.begin; i < n.end; ++i)
      if (boxes_[items_[i]].intersects(box)) out.push_back(items_[i]);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace ralign
