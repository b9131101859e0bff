#include "volume/tet_reference.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "metric/tet_quality.hpp"
#include "ralign/errors.hpp"

namespace ralign {
namespace {

void check(const TetMesh& mesh) {
  const std::vector<MeshIssue> issues = check_tet_mesh(mesh, 3);
  if (issues.empty()) return;
  std::ostringstream s;
  for (std::size_t i = 0; i < issues.size(); ++i) s << (i ? "; " : "") << issues[i].message;
  throw MeshError(s.str());
}

// The unit normal of boundary face f, out of the mesh.
Vec3 face_normal(const TetMesh& m, const std::array<int, 3>& f) {
  return (m.nodes[f[1]] - m.nodes[f[0]]).cross(m.nodes[f[2]] - m.nodes[f[0]]).normalized();
}

// The boundary faces' normals at each boundary node.
std::vector<std::vector<Vec3>> normals_at_nodes(const TetMesh& m, const TetTopology& topo) {
  std::vector<std::vector<Vec3>> out(m.num_nodes());
  for (int f : topo.boundary_faces) {
    const Vec3 n = face_normal(m, topo.faces[f]);
    for (int v : topo.faces[f]) out[v].push_back(n);
  }
  return out;
}

// Groups normals within `cos_limit` of a group's first; a group whose
// members are not all parallel to 1e-9 is curved.
struct Region {
  Vec3 normal;
  bool flat = true;
};
std::vector<Region> regions_of(const std::vector<Vec3>& normals, double cos_limit) {
  std::vector<Region> out;
  for (const Vec3& n : normals) {
    Region* home = nullptr;
    for (Region& r : out)
      if (r.normal.dot(n) > cos_limit) home = &r;
    if (!home) {
      out.push_back({n, true});
      continue;
    }
    if (home->normal.cross(n).norm() > 1e-9) home->flat = false;
  }
  return out;
}

BoundaryMotion motion_of(const Vec3& x, const std::vector<Vec3>& normals, double cos_limit) {
  BoundaryMotion b;
  if (normals.empty()) return b;
  b.kind = BoundaryMotion::Kind::Fixed;
  b.point = x;
  const std::vector<Region> regions = regions_of(normals, cos_limit);
  for (const Region& r : regions)
    if (!r.flat) return b;  // a curved wall: the node stays
  if (regions.size() == 1) {
    b.kind = BoundaryMotion::Kind::Plane;
    b.dir = regions[0].normal;
  } else if (regions.size() == 2) {
    b.kind = BoundaryMotion::Kind::Line;
    b.dir = regions[0].normal.cross(regions[1].normal).normalized();
  }
  return b;
}

}  // namespace

Vec3 onto(const BoundaryMotion& b, const Vec3& x) {
  switch (b.kind) {
    case BoundaryMotion::Kind::Plane:
      return x - (x - b.point).dot(b.dir) * b.dir;
    case BoundaryMotion::Kind::Line:
      return b.point + (x - b.point).dot(b.dir) * b.dir;
    case BoundaryMotion::Kind::Fixed:
      return b.point;
    default:
      return x;
  }
}

TetReference::TetReference(TetMesh m, const Tuning& tuning)
    : mesh((check(m), std::move(m))),
      flipped(orient_consistently(mesh)),
      topo(build_tet_topology(mesh)) {
  const int nv = mesh.num_nodes();
  node_size.assign(nv, 0);
  reach.assign(nv, 0);
  std::vector<int> count(nv, 0);
  double sum = 0;
  for (const auto& [a, b] : topo.edges) {
    const double l = (mesh.nodes[a] - mesh.nodes[b]).norm();
    for (int v : {a, b}) {
      node_size[v] += l;
      reach[v] = std::max(reach[v], l);
      ++count[v];
    }
    sum += l;
  }
  for (int v = 0; v < nv; ++v)
    if (count[v]) node_size[v] /= count[v];
  mean_edge = topo.edges.empty() ? 0 : sum / static_cast<double>(topo.edges.size());
  const double cos_limit = std::cos(tuning.boundary_corner_angle * M_PI / 180.0);
  const std::vector<std::vector<Vec3>> normals = normals_at_nodes(mesh, topo);
  boundary.resize(nv);
  for (int v = 0; v < nv; ++v) boundary[v] = motion_of(mesh.nodes[v], normals[v], cos_limit);
  tet_quality = tet_qualities(mesh);
  quality = summarize_quality(tet_quality);
  inverted = quality.inverted;
}

}  // namespace ralign
