#include "geometry/surface.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace ralign {

PlaneFrame frame_of(const CurvePlane& p) { return PlaneFrame::at(p.origin, p.normal); }

namespace {

Vec3 face_normal(const Mesh& m, const Triangle& t) {
  return (m.nodes[t[1]] - m.nodes[t[0]]).cross(m.nodes[t[2]] - m.nodes[t[0]]).normalized();
}

// Barycentric coordinates of q in the plane triangle (a, b, c).
bool barycentric(const Vec2& q, const Vec2& a, const Vec2& b, const Vec2& c, Vec3& w) {
  const double d = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  if (d == 0) return false;
  w.y() = ((q - a).x() * (c - a).y() - (q - a).y() * (c - a).x()) / d;
  w.z() = ((b - a).x() * (q - a).y() - (b - a).y() * (q - a).x()) / d;
  w.x() = 1 - w.y() - w.z();
  const double tol = -1e-12;
  return w.x() >= tol && w.y() >= tol && w.z() >= tol;
}

Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Ericson, Real-Time Collision Detection, 5.1.5.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace

ReferenceSurface::ReferenceSurface(const Mesh& mesh, const Topology& topo, const PlaneFrame& plane)
    : mesh_(&mesh), topo_(&topo), plane_(plane) {
  normals_.reserve(mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) normals_.push_back(face_normal(mesh, t));
  // Faces seen edge-on add nothing; faces turned away still count, so that a
  // surface folding over the plane is seen as such.
  std::vector<int> facing;
  for (int f = 0; f < mesh.num_triangles(); ++f)
    if (std::abs(normals_[f].dot(plane_.n)) > 1e-12) facing.push_back(f);
  std::vector<Box2> boxes;
  for (int f : facing) {
    Box2 box;
    for (int v : mesh.triangles[f]) box.extend(plane_.to_plane(mesh.nodes[v]));
    boxes.push_back(box);
  }
  grid_ = BoxGrid(boxes, facing);
}

int ReferenceSurface::lift(const Vec2& q, SurfacePoint& out) const {
  const auto [begin, end] = grid_.at(q);
  int hits = 0;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> heights;
  for (const int* f = begin; f != end; ++f) {
    const Triangle& t = mesh_->triangles[*f];
    const Vec3 &A = mesh_->nodes[t[0]], &B = mesh_->nodes[t[1]], &C = mesh_->nodes[t[2]];
    Vec3 w;
    if (!barycentric(q, plane_.to_plane(A), plane_.to_plane(B), plane_.to_plane(C), w)) continue;
    const Vec3 p = w.x() * A + w.y() * B + w.z() * C;
    const double s = (p - plane_.origin).dot(plane_.n);
    if (s < -1e-12) continue;
    // A point on an edge or vertex is found in each face around it: count
    // distinct heights only.
    const bool seen = std::any_of(heights.begin(), heights.end(), [&](double h) {
      return std::abs(h - s) <= 1e-9 * (1 + std::abs(s));
    });
    if (!seen) {
      heights.push_back(s);
      ++hits;
    }
    if (s < best) {
      best = s;
      out = {p, *f};
    }
  }
  return hits;
}

SurfacePoint ReferenceSurface::closest(const Vec3& x, int face) const {
  // Faces within two rings of the vertices of `face`.
  std::vector<int> faces;
  std::vector<int> verts(mesh_->triangles[face].begin(), mesh_->triangles[face].end());
  for (int ring = 0; ring < 2; ++ring) {
    std::vector<int> next;
    for (int v : verts)
      for (const int* w = topo_->neighbours_begin(v); w != topo_->neighbours_end(v); ++w)
        next.push_back(*w);
    verts.insert(verts.end(), next.begin(), next.end());
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
  }
  for (int v : verts)
    for (const int* f = topo_->triangles_begin(v); f != topo_->triangles_end(v); ++f)
      faces.push_back(*f);
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  SurfacePoint best{x, face};
  double d = std::numeric_limits<double>::infinity();
  for (int f : faces) {
    const Triangle& t = mesh_->triangles[f];
    const Vec3 p =
        closest_on_triangle(x, mesh_->nodes[t[0]], mesh_->nodes[t[1]], mesh_->nodes[t[2]]);
    if ((p - x).squaredNorm() < d) {
      d = (p - x).squaredNorm();
      best = {p, f};
    }
  }
  return best;
}

}  // namespace ralign
