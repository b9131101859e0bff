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
  // (each at most once, in (curve, segment) order). Clears out first.
  void query(const Box2& box, std::vector<SegmentRef>& out) const;
  bool empty() const { return boxes_.empty(); }

 private:
  // Uniform grid of buckets over the boxes' extent.
  std::vector<Box2> boxes_;
  std::vector<SegmentRef> refs_;
  Box2 extent_;
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<int> bucket_offset_, bucket_items_;
  mutable std::vector<unsigned> stamp_;
  mutable unsigned epoch_ = 0;
};

}  // namespace ralign
