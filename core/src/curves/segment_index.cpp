// Uniform grid over the boxes R_Qi of section 4.2: the candidate segments of a
// node are those whose box meets R_q, found from the few cells R_q covers.
#include "curves/segment_index.hpp"

#include <algorithm>
#include <cmath>

namespace ralign {
namespace {

// Median of max(width, height) over the boxes: cells about one segment wide
// keep both the entries per segment and the segments per cell small.
double median_box_size(const std::vector<Box2>& boxes) {
  std::vector<double> size;
  size.reserve(boxes.size());
  for (const Box2& b : boxes) size.push_back((b.hi - b.lo).maxCoeff());
  auto mid = size.begin() + static_cast<long>(size.size() / 2);
  std::nth_element(size.begin(), mid, size.end());
  return *mid;
}

// Cells along a side of length `side`, at least one (a double: no overflow
// before the cap below applies).
double cells_along(double side, double cell) { return std::max(1.0, std::ceil(side / cell)); }

// Cell size: the median box size, enlarged until the grid has at most a few
// cells per segment (so memory stays linear in the number of segments even
// when a few long segments spread the extent).
double choose_cell(const std::vector<Box2>& boxes, const Box2& extent) {
  const Vec2 side = extent.hi - extent.lo;
  double cell = median_box_size(boxes);
  if (!(cell > 0.0)) cell = std::max(side.maxCoeff(), 1.0);
  const double cap = 4.0 * static_cast<double>(boxes.size()) + 16.0;
  auto cells = [&](double h) { return cells_along(side.x(), h) * cells_along(side.y(), h); };
  if (cells(cell) > cap) cell = std::max(cell, std::sqrt(side.x() * side.y() / cap));
  while (cells(cell) > cap) cell *= 1.25;
  return cell;
}

}  // namespace

int SegmentIndex::cell_x(double x) const {
  const double f = std::floor((x - extent_.lo.x()) / cell_);
  return static_cast<int>(std::clamp(f, 0.0, static_cast<double>(nx_ - 1)));
}

int SegmentIndex::cell_y(double y) const {
  const double f = std::floor((y - extent_.lo.y()) / cell_);
  return static_cast<int>(std::clamp(f, 0.0, static_cast<double>(ny_ - 1)));
}

SegmentIndex::SegmentIndex(const std::vector<Curve>& curves) {
  for (int c = 0; c < static_cast<int>(curves.size()); ++c) {
    for (int s = 0; s < curves[c].num_segments(); ++s) {
      boxes_.push_back(curves[c].segments[s].bbox());
      refs_.push_back({c, s});
      extent_.extend(boxes_.back().lo);
      extent_.extend(boxes_.back().hi);
    }
  }
  if (boxes_.empty()) return;
  cell_ = choose_cell(boxes_, extent_);
  nx_ = static_cast<int>(cells_along(extent_.hi.x() - extent_.lo.x(), cell_));
  ny_ = static_cast<int>(cells_along(extent_.hi.y() - extent_.lo.y(), cell_));

  // Counting sort of (cell, item) pairs, items in order so that each bucket
  // lists its segments in (curve, segment) order.
  bucket_offset_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
  auto for_each_cell = [&](const Box2& b, auto&& f) {
    for (int iy = cell_y(b.lo.y()); iy <= cell_y(b.hi.y()); ++iy) {
      for (int ix = cell_x(b.lo.x()); ix <= cell_x(b.hi.x()); ++ix) f(iy * nx_ + ix);
    }
  };
  for (const Box2& b : boxes_) for_each_cell(b, [&](int cell) { ++bucket_offset_[cell + 1]; });
  for (size_t k = 1; k < bucket_offset_.size(); ++k) bucket_offset_[k] += bucket_offset_[k - 1];
  entries_.resize(bucket_offset_.back());
  std::vector<int> fill(bucket_offset_.begin(), bucket_offset_.end() - 1);
  for (int i = 0; i < static_cast<int>(boxes_.size()); ++i) {
    const Box2& b = boxes_[i];
    const Entry e{b, i, cell_x(b.lo.x()), cell_y(b.lo.y())};
    for_each_cell(b, [&](int cell) { entries_[fill[cell]++] = e; });
  }
}

void SegmentIndex::query(const Box2& box, std::vector<SegmentRef>& out) const {
  out.clear();
  if (nx_ == 0 || !box.intersects(extent_)) return;  // also refuses NaN boxes
  const int x0 = cell_x(box.lo.x()), x1 = cell_x(box.hi.x());
  const int y0 = cell_y(box.lo.y()), y1 = cell_y(box.hi.y());
  for (int iy = y0; iy <= y1; ++iy) {
    for (int ix = x0; ix <= x1; ++ix) {
      const int cell = iy * nx_ + ix;
      for (int k = bucket_offset_[cell]; k < bucket_offset_[cell + 1]; ++k) {
        const Entry& e = entries_[k];
        // Report from the first shared cell only (see Entry).
        if (std::max(e.ix0, x0) != ix || std::max(e.iy0, y0) != iy) continue;
        if (e.box.intersects(box)) out.push_back(refs_[e.item]);
      }
    }
  }
  // One cell's bucket is already in order; several cells interleave.
  if (x1 > x0 || y1 > y0) {
    std::sort(out.begin(), out.end(), [](const SegmentRef& a, const SegmentRef& b) {
      return a.curve != b.curve ? a.curve < b.curve : a.segment < b.segment;
    });
  }
}

}  // namespace ralign
