// Plain geometric types shared by the whole core.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <limits>

namespace ralign {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Mat2 = Eigen::Matrix2d;

// The largest coordinate magnitude a mesh node or a curve point may have.
// The objective and its derivatives take lengths to the fourth power and
// beyond (sigma^2 with sigma an area), which overflow a double past about
// 1e77; a surface at z = 1e300 gave NaN qualities.
constexpr double kMaxCoordinate = 1e30;

// Axis-aligned box in the plane (the paper's R_q and R_Qi rectangles).
struct Box2 {
  Vec2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

  void extend(const Vec2& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool intersects(const Box2& o) const {
    return lo.x() <= o.hi.x() && o.lo.x() <= hi.x() && lo.y() <= o.hi.y() && o.lo.y() <= hi.y();
  }
  bool contains(const Vec2& p) const {
    return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y();
  }
  bool empty() const { return lo.x() > hi.x(); }
};

}  // namespace ralign
