#include "mesh/plane_frame.hpp"

#include <cmath>

namespace ralign {

PlaneFrame PlaneFrame::at(const Vec3& origin, const Vec3& normal) {
  PlaneFrame f;
  f.origin = origin;
  f.n = normal.normalized();
  // The axes of z = 0 stay x and y, so plane meshes keep their coordinates.
  const Vec3 ref = std::abs(f.n.z()) > 0.9 ? Vec3(1, 0, 0) : Vec3(0, 0, 1);
  f.e1 = (ref - ref.dot(f.n) * f.n).normalized();
  f.e2 = f.n.cross(f.e1);
  return f;
}

std::optional<PlaneFrame> plane_of(const Mesh& mesh, double tolerance) {
  Vec3 normal = Vec3::Zero();
  double edges = 0;
  for (const Triangle& t : mesh.triangles) {
    const Vec3 &a = mesh.nodes[t[0]], &b = mesh.nodes[t[1]], &c = mesh.nodes[t[2]];
    normal += (b - a).cross(c - a);
    edges += (b - a).norm() + (c - b).norm() + (a - c).norm();
  }
  if (mesh.triangles.empty() || !(normal.norm() > 0)) return std::nullopt;
  const Vec3 n = normal.normalized();
  const Vec3& p0 = mesh.nodes[mesh.triangles.front()[0]];
  const double offset = n.dot(p0);
  const double reach = tolerance * edges / (3.0 * mesh.num_triangles());
  for (const Triangle& t : mesh.triangles)
    for (int v : t)
      if (!(std::abs(n.dot(mesh.nodes[v]) - offset) <= reach)) return std::nullopt;
  return PlaneFrame::at(offset * n, n);
}

}  // namespace ralign
