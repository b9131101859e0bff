// Building the smooth surface: checks, orientation, features, sector
// normals, border cubics, patches and their boxes.
#include "surfaces/smooth_surface.hpp"

#include <algorithm>
#include <cmath>

#include "surfaces/sector_normals.hpp"
#include "surfaces/surface_check.hpp"

namespace ralign {
namespace {

EdgeControls reversed(EdgeControls c) {
  std::reverse(c.begin(), c.end());
  return c;
}

int corner_of(const Triangle& t, int v) { return t[0] == v ? 0 : t[1] == v ? 1 : 2; }

// The border cubic of every face edge (from vertex k+1 to k+2): a feature
// edge's from its curve's spline, any other's from the PN construction with
// the sector normals at its ends. Each is computed once and handed to the
// neighbour reversed, so shared borders are the same numbers on both sides.
std::vector<std::array<EdgeControls, 3>> border_cubics(const Mesh& tri, const SurfaceEdges& edges,
                                                       const SurfaceFeatures& features) {
  std::vector<std::array<EdgeControls, 3>> c(tri.num_triangles());
  for (int f = 0; f < tri.num_triangles(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (!features.is_feature[f][k]) continue;
      const EdgeOnCurve& e = features.on_curve[f][k];
      const EdgeControls u = features.curves[e.curve].curve.bezier(e.segment);
      c[f][k] = e.reversed ? reversed(u) : u;
    }
  }
  const std::vector<Vec3> normal = sector_normals(tri, edges, features, c);
  for (int f = 0; f < tri.num_triangles(); ++f) {
    const Triangle& t = tri.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const int g = edges.neighbour[f][k];
      if (features.is_feature[f][k] || g < f) continue;
      const int a = edge_from(t, k), b = edge_to(t, k);
      c[f][k] = pn_edge(tri.nodes[a], normal[3 * f + corner_of(t, a)], tri.nodes[b],
                        normal[3 * f + corner_of(t, b)]);
      c[g][edges.neighbour_edge[f][k]] = reversed(c[f][k]);
    }
  }
  return c;
}

// The patch's unit normal at its vertex i and the angle its borders make there.
std::pair<Vec3, double> corner_normal(const BezierTriangle& p, int i) {
  const Vec3 b = Vec3::Unit(i);
  // Edges k != i meet at vertex i; each runs from vertex k+1 to k+2.
  const EdgeControls e1 = p.edge((i + 1) % 3), e2 = p.edge((i + 2) % 3);
  const Vec3 t1 = e1[2] - e1[3];  // e1 ends at vertex i
  const Vec3 t2 = e2[1] - e2[0];  // e2 starts there
  return {p.normal(b[0], b[1]), std::atan2(t1.cross(t2).norm(), t1.dot(t2))};
}

std::vector<int> sorted_unique(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace

SmoothSurface::SmoothSurface(const SurfaceSpec& spec) : id_(spec.id), tri_(spec.triangulation) {
  check_surface(spec);
  orient_consistently(tri_);
  edges_ = build_surface_edges(tri_);
  features_ = find_features(tri_, edges_, spec);
  closed_ = std::all_of(edges_.neighbour.begin(), edges_.neighbour.end(),
                        [](const auto& n) { return n[0] >= 0 && n[1] >= 0 && n[2] >= 0; });
  prescribed_ = sorted_unique(spec.prescribed);
  std::vector<int> pinned = features_.corners;
  pinned.insert(pinned.end(), prescribed_.begin(), prescribed_.end());
  pinned_ = sorted_unique(pinned);

  const std::vector<std::array<EdgeControls, 3>> borders = border_cubics(tri_, edges_, features_);
  patches_.reserve(tri_.num_triangles());
  boxes_.reserve(tri_.num_triangles());
  for (const auto& b : borders) {
    patches_.push_back(pn_triangle(b));
    boxes_.push_back(patches_.back().bbox());
    bbox_.extend(boxes_.back());
  }
  tree_ = AabbTree(boxes_);

  vertex_normal_.assign(tri_.num_nodes(), Vec3::Zero());
  for (int f = 0; f < num_faces(); ++f) {
    for (int i = 0; i < 3; ++i) {
      const auto [n, angle] = corner_normal(patches_[f], i);
      vertex_normal_[tri_.triangles[f][i]] += angle * n;
    }
  }
  for (Vec3& n : vertex_normal_)
    if (n.norm() > 0) n.normalize();
}

}  // namespace ralign
