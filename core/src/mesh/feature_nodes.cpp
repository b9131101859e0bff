#include "mesh/feature_nodes.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace ralign {
namespace {

Vec3 face_normal(const Mesh& m, const Triangle& t) {
  return (m.nodes[t[1]] - m.nodes[t[0]]).cross(m.nodes[t[2]] - m.nodes[t[0]]).normalized();
}

}  // namespace

std::vector<char> feature_nodes(const Mesh& mesh, const Topology& topo, double degrees) {
  std::vector<char> feature(mesh.nodes.size(), 0);
  const double cos_limit = std::cos(degrees * M_PI / 180.0);
  std::unordered_map<std::uint64_t, int> first;
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Triangle& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      int a = t[k], b = t[(k + 1) % 3];
      if (a > b) std::swap(a, b);
      const std::uint64_t key =
          (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
      auto [it, inserted] = first.emplace(key, f);
      if (inserted) continue;
      const Vec3 n1 = face_normal(mesh, mesh.triangles[it->second]), n2 = face_normal(mesh, t);
      if (n1.dot(n2) < cos_limit) feature[a] = feature[b] = 1;
    }
  }
  (void)topo;
  return feature;
}

}  // namespace ralign
