#include "mesh/point_location.hpp"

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
  std::vector<Box2> boxes;
  std::vector<int> ids;
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    boxes.push_back(triangle_box(mesh, mesh.triangles[f]));
    ids.push_back(f);
  }
  grid_ = BoxGrid(boxes, ids);
}

int TriangleLocator::locate(const Mesh& mesh, const Vec2& p) const {
  const auto [begin, end] = grid_.at(p);
  for (const int* f = begin; f != end; ++f)
    if (inside(mesh, mesh.triangles[*f], p)) return *f;
  return -1;
}

}  // namespace ralign
