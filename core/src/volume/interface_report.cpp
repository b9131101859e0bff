#include "volume/interface_report.hpp"

#include <algorithm>
#include <cstdint>
#include <unordered_map>

#include "volume/crossings.hpp"

namespace ralign {
namespace {

constexpr int kCrossing = 2;
constexpr int kMaxCrossingsListed = 5;

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

// The side of tetrahedron t of surface k: its nodes' (strict ones agree
// unless it crosses, kCrossing), or for one with every node on the surface
// its centroid's; 0 when no node is near the surface.
int tet_side(const VolumeProblem& p, const VolumeState& s, const std::vector<signed char>& side,
             int t, int k) {
  const Tet& tet = p.ref.mesh.tets[t];
  bool minus = false, plus = false, all_on = true;
  for (int v : tet) {
    const int sv = side[v];
    minus |= sv < 0;
    plus |= sv > 0;
    all_on &= s.on_surface(v) && s.place[v].surface == k;
  }
  if (minus && plus) return kCrossing;
  if (minus || plus) return minus ? -1 : 1;
  if (!all_on) return 0;
  const Vec3 c = (s.x[tet[0]] + s.x[tet[1]] + s.x[tet[2]] + s.x[tet[3]]) / 4.0;
  return p.surfaces[k].signed_distance(c) < 0 ? -1 : 1;
}

double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * (b - a).cross(c - a).norm();
}

// The area of the surface's cut through tetrahedron t, as the zero set of
// the signed distance interpolated linearly over it (a triangle or a
// quadrilateral).
double cut_area(const VolumeProblem& p, const VolumeState& s, int t, int k) {
  const Tet& tet = p.ref.mesh.tets[t];
  double d[4];
  for (int i = 0; i < 4; ++i) d[i] = p.surfaces[k].signed_distance(s.x[tet[i]]);
  std::vector<Vec3> cut;
  static constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  for (const auto& [i, j] : kEdges)
    if ((d[i] < 0) != (d[j] < 0)) {
      const double w = d[i] / (d[i] - d[j]);
      cut.push_back(s.x[tet[i]] + w * (s.x[tet[j]] - s.x[tet[i]]));
    }
  if (cut.size() < 3) return 0;
  double area = triangle_area(cut[0], cut[1], cut[2]);
  // Four points (two nodes on each side): the quadrilateral's two
  // triangles, whichever diagonal is inside it.
  if (cut.size() == 4)
    area = std::max(triangle_area(cut[0], cut[1], cut[3]) + triangle_area(cut[0], cut[3], cut[2]),
                    area + triangle_area(cut[1], cut[2], cut[3]));
  return area;
}

// The faces between a tetrahedron on one side and one on the other.
std::vector<int> interface_faces(const VolumeProblem& p, const VolumeState& s,
                                 const std::vector<signed char>& node_side, int k,
                                 std::vector<int>& crossing) {
  std::unordered_map<int, int> side;
  for (int v : p.band)
    for (const int* t = p.ref.topo.tets_begin(v); t != p.ref.topo.tets_end(v); ++t)
      if (!side.count(*t)) side[*t] = tet_side(p, s, node_side, *t, k);
  std::vector<int> faces;
  for (const auto& [t, st] : side) {
    if (st == kCrossing) crossing.push_back(t);
    if (st != -1) continue;
    for (int f : p.ref.topo.tet_faces[t]) {
      const auto& [t0, t1] = p.ref.topo.face_tets[f];
      const int other = t0 == t ? t1 : t0;
      if (other < 0) continue;
      const auto it = side.find(other);
      if (it != side.end() && it->second == 1) faces.push_back(f);
    }
  }
  std::sort(faces.begin(), faces.end());
  std::sort(crossing.begin(), crossing.end());
  return faces;
}

}  // namespace

int euler_characteristic(const Mesh& m) {
  std::unordered_map<std::uint64_t, int> edges;
  std::vector<char> used(m.num_nodes(), 0);
  for (const Triangle& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      used[t[k]] = 1;
      ++edges[edge_key(t[k], t[(k + 1) % 3])];
    }
  const int nv = static_cast<int>(std::count(used.begin(), used.end(), 1));
  return nv - static_cast<int>(edges.size()) + m.num_triangles();
}

SurfaceReport surface_report(const VolumeProblem& p, const VolumeState& s, int k) {
  const SmoothSurface& surface = p.surfaces[k];
  SurfaceReport r;
  r.id = surface.id();
  r.closed = surface.closed();
  r.expected_euler = euler_characteristic(surface.triangulation());
  std::vector<int> crossing;
  const std::vector<signed char> node_side = current_sides(p, s, k);
  const std::vector<int> faces = interface_faces(p, s, node_side, k, crossing);
  r.faces = static_cast<int>(faces.size());
  r.crossing_tets = static_cast<int>(crossing.size());
  for (int i = 0; i < std::min(r.crossing_tets, kMaxCrossingsListed); ++i) {
    const Tet& t = p.ref.mesh.tets[crossing[i]];
    r.crossing_at.push_back((s.x[t[0]] + s.x[t[1]] + s.x[t[2]] + s.x[t[3]]) / 4.0);
  }
  r.crossing_edges = static_cast<int>(crossing_edges(p, node_side).size());
  for (int v : p.band) r.nodes_on_surface += s.on_surface(v) && s.place[v].surface == k;
  for (int t = 0; t < p.ref.mesh.num_tets(); ++t) {
    bool all = true;
    for (int v : p.ref.mesh.tets[t]) all &= s.on_surface(v) && s.place[v].surface == k;
    r.flat_tets += all;
  }

  // The faces' topology: every edge in two faces, or on the border in one
  // with both nodes on the domain boundary.
  std::unordered_map<std::uint64_t, int> edge_faces;
  std::vector<int> nodes;
  double face_area = 0;
  for (int f : faces) {
    const auto& n = p.ref.topo.faces[f];
    face_area += triangle_area(s.x[n[0]], s.x[n[1]], s.x[n[2]]);
    for (int i = 0; i < 3; ++i) {
      nodes.push_back(n[i]);
      ++edge_faces[edge_key(n[i], n[(i + 1) % 3])];
    }
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  bool manifold = !faces.empty();
  for (const auto& [key, count] : edge_faces) {
    const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
    const bool border_ok =
        !r.closed && count == 1 && p.ref.topo.is_boundary_node[a] && p.ref.topo.is_boundary_node[b];
    manifold &= count == 2 || border_ok;
  }
  r.euler = static_cast<int>(nodes.size()) - static_cast<int>(edge_faces.size()) + r.faces;
  r.watertight = manifold && r.euler == r.expected_euler;

  double cut = 0;
  for (int t : crossing) cut += cut_area(p, s, t, k);
  r.area = face_area + cut;
  r.coverage = r.area > 0 ? face_area / r.area : 0;
  return r;
}

bool surface_aligned(const SurfaceReport& r) {
  return r.watertight && r.crossing_tets == 0 && r.crossing_edges == 0 &&
         r.pinned_met == r.pinned_total;
}

}  // namespace ralign
