// Spatial index over the Bezier bounding boxes R_Qi of every segment of every
// curve, so that the candidate test R_q ∩ R_Qi != ∅ (section 4.2) is a lookup,
// not a scan of all segments.
#pragma once

#include <vector>

#include "ralign/spline.hpp"

namespace ralign {

struct SegmentRef {
  int curve;
  int segment;
  bool operator==(const SegmentRef& o) const { return curve == o.curve && segment == o.segment; }
};

class SegmentIndex {
 public:
  SegmentIndex() = default;
  explicit SegmentIndex(const std::vector<Curve>& curves);

  // Appends to out every segment whose control-point box intersects box
  // (each at most once, in (curve, segment) order). Clears out first. Does
  // not allocate once out has grown to the largest answer, and keeps no
  // state: concurrent queries on one index are safe.
  void query(const Box2& box, std::vector<SegmentRef>& out) const;
  bool empty() const { return boxes_.empty(); }
  int size() const { return static_cast<int>(boxes_.size()); }

 private:
  // One per (grid cell, segment whose box overlaps the cell). A segment
  // spanning several cells is reported only from the first cell, in x and in
  // y, that the query and the segment share: deduplication without stamps.
  struct Entry {
    Box2 box;
    int item;      // index into boxes_ / refs_
    int ix0, iy0;  // first cell of the segment's box
  };
  int cell_x(double x) const;
  int cell_y(double y) const;

  // Uniform grid of buckets over the boxes' extent.
  std::vector<Box2> boxes_;  // item order is (curve, segment) order
  std::vector<SegmentRef> refs_;
  Box2 extent_;
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<int> bucket_offset_;  // nx * ny + 1, into entries_, cell (ix, iy) at iy * nx + ix
  std::vector<Entry> entries_;      // per bucket in item order
};

}  // namespace ralign
