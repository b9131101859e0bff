#include "ralign/point_location.hpp"

#include <algorithm>
#include <cmath>

namespace ralign {
namespace {

Box2 triangle_box(const Mesh& m, const Triangle& t) {
  Box2 b;
  for (int v : t) b.extend(m.xy(v));
  return b;
}

bool inside(const Mesh& m, const Triangle& t, const Vec2& p) {
  const Vec2 a = m.xy(t[0]), b = m.xy(t[1]), c = m.xy(t[2]);
  auto cross = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double area = cross(b - a, c - a);
  const double tol = -1e-12 * std::abs(area);
  const double s = std::copysign(1.0, area);
  return s * cross(b - a, p - a) >= tol && s * cross(c - b, p - b) >= tol &&
         s * cross(a - c, p - c) >= tol;
}

}  // namespace

TriangleLocator::TriangleLocator(const Mesh& mesh) {
  for (const Vec3& p : mesh.nodes) extent_.extend(p.head<2>());
  const double w = extent_.hi.x() - extent_.lo.x(), h = extent_.hi.y() - extent_.lo.y();
  const double cells = std::max(1.0, static_cast<double>(mesh.triangles.size()) / 2.0);
  cell_ = std::max(std::sqrt(std::max(w * h, 1e-300) / cells), 1e-12 * std::max(w, h));
  nx_ = std::max(1, static_cast<int>(std::ceil(w / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil(h / cell_)));
  std::vector<std::vector<int>> buckets(static_cast<size_t>(nx_) * ny_);
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Box2 b = triangle_box(mesh, mesh.triangles[f]);
    const int x0 = std::clamp(static_cast<int>((b.lo.x() - extent_.lo.x()) / cell_), 0, nx_ - 1);
    const int x1 = std::clamp(static_cast<int>((b.hi.x() - extent_.lo.x()) / cell_), 0, nx_ - 1);
    const int y0 = std::clamp(static_cast<int>((b.lo.y() - extent_.lo.y()) / cell_), 0, ny_ - 1);
    const int y1 = std::clamp(static_cast<int>((b.hi.y() - extent_.lo.y()) / cell_), 0, ny_ - 1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) buckets[static_cast<size_t>(y) * nx_ + x].push_back(f);
  }
  offset_.assign(buckets.size() + 1, 0);
  for (size_t i = 0; i < buckets.size(); ++i) offset_[i + 1] = offset_[i] + buckets[i].size();
  for (const auto& b : buckets) items_.insert(items_.end(), b.begin(), b.end());
}

int TriangleLocator::locate(const Mesh& mesh, const Vec2& p) const {
  if (offset_.empty() || !extent_.contains(p)) return -1;
  const int x = std::clamp(static_cast<int>((p.x() - extent_.lo.x()) / cell_), 0, nx_ - 1);
  const int y = std::clamp(static_cast<int>((p.y() - extent_.lo.y()) / cell_), 0, ny_ - 1);
  const size_t cell = static_cast<size_t>(y) * nx_ + x;
  for (int i = offset_[cell]; i < offset_[cell + 1]; ++i)
    if (inside(mesh, mesh.triangles[items_[i]], p)) return items_[i];
  return -1;
}

}  // namespace ralign
