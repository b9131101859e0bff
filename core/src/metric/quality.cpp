#include "ralign/quality.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "mesh/plane_frame.hpp"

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

namespace {

Vec3 area_normal(const Mesh& m, const Triangle& t) {
  return (m.nodes[t[1]] - m.nodes[t[0]]).cross(m.nodes[t[2]] - m.nodes[t[0]]);
}

double unsigned_quality(const Mesh& m, const Triangle& t) {
  return mean_ratio(m.nodes[t[0]], m.nodes[t[1]], m.nodes[t[2]]);
}

// Each triangle in its own plane. A surface alone has no orientation a
// triangle could be turned against (it is oriented consistently when read,
// and a sharp ridge turns normals as a fold does): none is inverted, as
// none is in the aligner's reference surface.
std::vector<double> surface_qualities(const Mesh& mesh) {
  std::vector<double> q(mesh.triangles.size());
  for (int f = 0; f < mesh.num_triangles(); ++f) q[f] = unsigned_quality(mesh, mesh.triangles[f]);
  return q;
}

}  // namespace

std::vector<double> mesh_qualities(const Mesh& mesh) {
  if (is_planar(mesh)) return triangle_qualities(mesh);
  const std::optional<PlaneFrame> plane = plane_of(mesh, kPlaneTolerance);
  if (!plane) return surface_qualities(mesh);
  std::vector<double> q(mesh.triangles.size());
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Triangle& t = mesh.triangles[f];
    q[f] = mean_ratio(plane->to_plane(mesh.nodes[t[0]]), plane->to_plane(mesh.nodes[t[1]]),
                      plane->to_plane(mesh.nodes[t[2]]));
  }
  return q;
}

std::vector<double> mesh_qualities(const Mesh& mesh, const Mesh& reference) {
  if (mesh.triangles != reference.triangles)
    throw std::invalid_argument("mesh_qualities: the reference mesh has other triangles");
  std::vector<double> q(mesh.triangles.size());
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Triangle& t = mesh.triangles[f];
    const bool turned = area_normal(mesh, t).dot(area_normal(reference, t)) <= 0;
    q[f] = turned ? -unsigned_quality(mesh, t) : unsigned_quality(mesh, t);
  }
  return q;
}

namespace {

// The histogram bin of a quality; -1 for an inverted or not finite one
// (an overflow upstream: no valid triangle, and never an index).
int bin_of(double v) {
  if (!(v > 0) || !std::isfinite(v)) return -1;
  return static_cast<int>(std::min(v, 0.99) * 10.0);
}

void count_in(QualitySummary& s, double v, int k) {
  const int b = bin_of(v);
  if (b < 0) {
    s.inverted += k;
  } else {
    s.histogram[b] += k;
  }
}

// min, max and mean of q. Branch-free in four independent lanes, so that
// it pipelines (and vectorises where it can): a warm step on a large mesh
// scans every triangle's quality.
void scan_extremes(const std::vector<double>& q, QualitySummary& s) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double lo[4] = {inf, inf, inf, inf}, hi[4] = {-inf, -inf, -inf, -inf}, sum[4] = {0, 0, 0, 0};
  int nan[4] = {0, 0, 0, 0};
  const size_t n = q.size();
  size_t i = 0;
  for (; i + 4 <= n; i += 4)
    for (int k = 0; k < 4; ++k) {
      const double v = q[i + k];
      sum[k] += v;
      nan[k] |= v != v;
      lo[k] = v < lo[k] ? v : lo[k];
      hi[k] = v > hi[k] ? v : hi[k];
    }
  for (; i < n; ++i) {
    const double v = q[i];
    sum[0] += v;
    nan[0] |= v != v;
    lo[0] = v < lo[0] ? v : lo[0];
    hi[0] = v > hi[0] ? v : hi[0];
  }
  s.min = std::min(std::min(lo[0], lo[1]), std::min(lo[2], lo[3]));
  s.max = std::max(std::max(hi[0], hi[1]), std::max(hi[2], hi[3]));
  s.mean = ((sum[0] + sum[1]) + (sum[2] + sum[3])) / static_cast<double>(n);
  // The comparisons pass a NaN by; the summary must not hide one.
  if (nan[0] | nan[1] | nan[2] | nan[3])
    s.min = s.max = s.mean = std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

QualitySummary summarize_quality(const std::vector<double>& q) {
  QualitySummary s;
  s.count = static_cast<int>(q.size());
  if (q.empty()) return s;
  for (double v : q) count_in(s, v, 1);
  scan_extremes(q, s);
  return s;
}

QualitySummary summarize_quality(const std::vector<double>& q, const QualitySummary& before,
                                 const std::vector<std::pair<double, double>>& changes) {
  QualitySummary s = before;
  if (q.empty()) return s;
  for (const auto& [from, to] : changes) {
    count_in(s, from, -1);
    count_in(s, to, 1);
  }
  scan_extremes(q, s);
  return s;
}

QualitySummary summarize_quality(const Mesh& mesh) {
  return summarize_quality(mesh_qualities(mesh));
}

}  // namespace ralign
