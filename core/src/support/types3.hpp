// Plain 3-D types beside types.hpp's Vec3: the 3 x 3 matrix of the 3-D
// objective's Hessian and the axis-aligned box of surface patches.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <limits>

#include "ralign/types.hpp"

namespace ralign {

using Mat3 = Eigen::Matrix3d;

struct Box3 {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());

  void extend(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Box3& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  bool empty() const { return lo.x() > hi.x(); }
  bool contains(const Vec3& p) const {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
  bool intersects(const Box3& o) const {
    return (lo.array() <= o.hi.array()).all() && (o.lo.array() <= hi.array()).all();
  }
  Vec3 centre() const { return 0.5 * (lo + hi); }
  // Squared distance from p to the box (0 inside).
  double squared_distance(const Vec3& p) const {
    return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
  }
};

}  // namespace ralign
