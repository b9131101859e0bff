#include "ralign/quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ralign {
namespace {
const double kSqrt3 = std::sqrt(3.0);
}

double mean_ratio(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 e1 = b - a, e2 = c - a, e3 = c - b;
  const double twice_area = e1.x() * e2.y() - e1.y() * e2.x();
  const double sum = e1.squaredNorm() + e2.squaredNorm() + e3.squaredNorm();
  return sum > 0 ? 2.0 * kSqrt3 * twice_area / sum : 0.0;
}

double mean_ratio(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a, e3 = c - b;
  const double twice_area = e1.cross(e2).norm();
  const double sum = e1.squaredNorm() + e2.squaredNorm() + e3.squaredNorm();
  return sum > 0 ? 2.0 * kSqrt3 * twice_area / sum : 0.0;
}

double condition_number_quality(const Vec2& a, const Vec2& b, const Vec2& c) {
  // S = A W^-1 maps the equilateral triangle onto (a, b, c); kappa = |S||S^-1|.
  Mat2 A;
  A.col(0) = b - a;
  A.col(1) = c - a;
  Mat2 W;
  W << 1.0, 0.5, 0.0, kSqrt3 / 2.0;
  const Mat2 S = A * W.inverse();
  const double det = S.determinant();
  if (det == 0.0) return 0.0;
  const double kappa = S.norm() * S.inverse().norm();
  return std::copysign(2.0 / kappa, det);
}

std::vector<double> triangle_qualities(const Mesh& mesh) {
  std::vector<double> q(mesh.triangles.size());
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Triangle& t = mesh.triangles[f];
    q[f] = mean_ratio(mesh.xy(t[0]), mesh.xy(t[1]), mesh.xy(t[2]));
  }
  return q;
}

QualitySummary summarize_quality(const std::vector<double>& q) {
  QualitySummary s;
  s.count = static_cast<int>(q.size());
  if (q.empty()) return s;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -s.min;
  double sum = 0;
  bool nan = false;
  for (double v : q) {
    sum += v;
    nan = nan || std::isnan(v);
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
    // Not finite (an overflow upstream): no valid triangle, and no bin, so
    // that it never becomes an index.
    if (!(v > 0) || !std::isfinite(v)) {
      ++s.inverted;
    } else {
      ++s.histogram[static_cast<int>(std::min(v, 0.99) * 10.0)];
    }
  }
  s.mean = sum / static_cast<double>(q.size());
  // std::min and std::max pass a NaN by; the summary must not hide one.
  if (nan) s.min = s.max = s.mean = std::numeric_limits<double>::quiet_NaN();
  return s;
}

QualitySummary summarize_quality(const Mesh& mesh) {
  return summarize_quality(triangle_qualities(mesh));
}

}  // namespace ralign
