#include "surfaces/sector_normals.hpp"

#include <algorithm>
#include <cmath>

namespace ralign {
namespace {

// Two feature tangents closer to (anti)parallel than this (sine of the
// angle) span no plane: the sector normal is then only made perpendicular
// to their common direction.
constexpr double kMinSine = 0.17;  // about 10 degrees

double corner_angle(const Mesh& m, int f, int i) {
  const Triangle& t = m.triangles[f];
  const Vec3 a = m.nodes[t[(i + 1) % 3]] - m.nodes[t[i]];
  const Vec3 b = m.nodes[t[(i + 2) % 3]] - m.nodes[t[i]];
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

Vec3 face_normal(const Mesh& m, int f) {
  const Triangle& t = m.triangles[f];
  return (m.nodes[t[1]] - m.nodes[t[0]]).cross(m.nodes[t[2]] - m.nodes[t[0]]).normalized();
}

// Unit tangent at the vertex of corner i of face f along the face's edge k
// (k != i), from the edge's border cubic, pointing away from the vertex.
Vec3 tangent_at(const EdgeControls& c, bool from_start) {
  const Vec3 t = from_start ? c[1] - c[0] : c[2] - c[3];
  return t.normalized();
}

struct Sector {
  Vec3 normal = Vec3::Zero();
  std::vector<std::pair<int, Vec3>>
      bounds;  // (other vertex, tangent) of the bounding feature edges
};

// n made perpendicular to the bounding feature tangents: one direction, or
// the plane of two (oriented like n).
Vec3 fit_to_bounds(const Vec3& n, const std::vector<std::pair<int, Vec3>>& bounds) {
  if (bounds.empty()) return n;
  const Vec3& t0 = bounds[0].second;
  if (bounds.size() >= 2) {
    const Vec3& t1 = bounds[1].second;
    const Vec3 c = t0.cross(t1);
    if (c.norm() > kMinSine) return n.dot(c) >= 0 ? c.normalized() : Vec3(-c.normalized());
    const Vec3 d = (t0 - t1).normalized();  // nearly opposite: the curve through the vertex
    const Vec3 p = n - n.dot(d) * d;
    return p.norm() > 0 ? p.normalized() : n;
  }
  const Vec3 p = n - n.dot(t0) * t0;
  return p.norm() > 0 ? p.normalized() : n;
}

}  // namespace

std::vector<Vec3> sector_normals(const Mesh& tri, const SurfaceEdges& edges,
                                 const SurfaceFeatures& features,
                                 const std::vector<std::array<EdgeControls, 3>>& feature_controls) {
  const std::vector<int> group =
      corner_groups(tri, edges, [&](int f, int k) { return !features.is_feature[f][k]; });
  const int ngroups = group.empty() ? 0 : *std::max_element(group.begin(), group.end()) + 1;
  std::vector<Sector> sectors(ngroups);
  for (int f = 0; f < tri.num_triangles(); ++f) {
    const Vec3 n = face_normal(tri, f);
    for (int i = 0; i < 3; ++i) {
      Sector& s = sectors[group[3 * f + i]];
      s.normal += corner_angle(tri, f, i) * n;
      // The two edges of the face at vertex i are the edges k != i.
      for (int k = 0; k < 3; ++k) {
        if (k == i || !features.is_feature[f][k]) continue;
        const bool from_start = edge_from(tri.triangles[f], k) == tri.triangles[f][i];
        const int other =
            from_start ? edge_to(tri.triangles[f], k) : edge_from(tri.triangles[f], k);
        const bool known = std::any_of(s.bounds.begin(), s.bounds.end(),
                                       [&](const auto& b) { return b.first == other; });
        if (!known) s.bounds.emplace_back(other, tangent_at(feature_controls[f][k], from_start));
      }
    }
  }
  std::vector<Vec3> out(3 * tri.num_triangles());
  std::vector<Vec3> fitted(ngroups);
  for (int g = 0; g < ngroups; ++g) {
    std::sort(sectors[g].bounds.begin(), sectors[g].bounds.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    fitted[g] = fit_to_bounds(sectors[g].normal.normalized(), sectors[g].bounds);
  }
  for (int c = 0; c < 3 * tri.num_triangles(); ++c) out[c] = fitted[group[c]];
  return out;
}

}  // namespace ralign
