#include "support/box_grid.hpp"

#include <algorithm>
#include <cmath>

namespace ralign {

int BoxGrid::cell_index(double v, double lo, int n) const {
  return std::clamp(static_cast<int>((v - lo) / cell_), 0, n - 1);
}

BoxGrid::BoxGrid(const std::vector<Box2>& boxes, const std::vector<int>& ids) {
  if (boxes.empty()) return;
  for (const Box2& b : boxes) {
    extent_.extend(b.lo);
    extent_.extend(b.hi);
  }
  const double w = extent_.hi.x() - extent_.lo.x(), h = extent_.hi.y() - extent_.lo.y();
  const double cells = std::max(1.0, static_cast<double>(boxes.size()) / 2.0);
  // At most `cells` cells along the longer side, so that a thin set of boxes
  // (a mesh a million times longer than wide) cannot ask for more cells
  // than an int counts: nx * ny stays about 2 * cells.
  cell_ = std::max(std::sqrt(std::max(w * h, 1e-300) / cells), std::max(w, h) / cells);
  nx_ = std::max(1, static_cast<int>(std::ceil(w / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(h / cell_)));
  std::vector<std::vector<int>> buckets(static_cast<size_t>(nx_) * ny_);
  for (size_t i = 0; i < boxes.size(); ++i) {
    const Box2& b = boxes[i];
    const int x0 = cell_index(b.lo.x(), extent_.lo.x(), nx_),
              x1 = cell_index(b.hi.x(), extent_.lo.x(), nx_);
    const int y0 = cell_index(b.lo.y(), extent_.lo.y(), ny_),
              y1 = cell_index(b.hi.y(), extent_.lo.y(), ny_);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) buckets[static_cast<size_t>(y) * nx_ + x].push_back(ids[i]);
  }
  offset_.assign(buckets.size() + 1, 0);
  for (size_t i = 0; i < buckets.size(); ++i) offset_[i + 1] = offset_[i] + buckets[i].size();
  for (const auto& b : buckets) items_.insert(items_.end(), b.begin(), b.end());
}

std::pair<const int*, const int*> BoxGrid::at(const Vec2& p) const {
  if (offset_.empty() || !extent_.contains(p)) return {nullptr, nullptr};
  const size_t cell = static_cast<size_t>(cell_index(p.y(), extent_.lo.y(), ny_)) * nx_ +
                      cell_index(p.x(), extent_.lo.x(), nx_);
  return {items_.data() + offset_[cell], items_.data() + offset_[cell + 1]};
}

}  // namespace ralign
