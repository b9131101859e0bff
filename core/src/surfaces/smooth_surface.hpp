// The smooth surface through a surface triangulation's vertices: one PN
// triangle (Vlachos et al., "Curved PN triangles", I3D 2001) per input
// triangle, so that a mesh aligned to it interpolates a smooth interface
// rather than the input's facets, as the paper's cubic splines interpolate
// a curve's points.
//
// Why PN triangles: each patch needs only its own triangle's vertices and
// vertex normals, neighbours share their border cubics exactly (watertight),
// the surface passes through every input vertex with the given normal
// there, and a patch is a cubic whose control net bounds it (boxes for the
// candidate search). The price: neighbouring patches meet tangent-
// continuously only at the vertices; along a shared border their normals
// differ by a small angle that falls with refinement.
//
// Sharp features: the faces around a vertex are split by its feature edges
// into sectors, each with its own vertex normal, so the surface is creased
// exactly along feature edges; a feature edge's border cubic is the segment
// of its feature curve's spline (space_curve.hpp), built from the curve
// alone, so both its patches and a node on the curve share it. Border
// edges of an open surface are features.
//
// Patch parameters (u, v), w = 1 - u - v: P(1, 0) is the face's vertex 0,
// P(0, 1) vertex 1, P(0, 0) vertex 2 (pn_triangle.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ralign/surface_spec.hpp"
#include "support/aabb_tree.hpp"
#include "surfaces/pn_triangle.hpp"
#include "surfaces/surface_edges.hpp"
#include "surfaces/surface_features.hpp"

namespace ralign {

struct SurfaceHit {
  int face = -1;
  double u = 0, v = 0;
  Vec3 point = Vec3::Zero();
  double distance = 0;
};

// Where a segment p + t (q - p) crosses the surface.
struct SegmentCrossing {
  double t = 0;
  Vec3 point = Vec3::Zero();  // on the segment
  SurfaceHit hit;             // the surface point nearest to it
};

class SmoothSurface {
 public:
  // Throws MeshError naming the surface id and the triangle, vertex or edge
  // for a triangulation check_surface refuses (surface_check.hpp).
  explicit SmoothSurface(const SurfaceSpec& spec);

  const std::string& id() const { return id_; }
  // The input triangulation, consistently oriented (closed: outwards).
  const Mesh& triangulation() const { return tri_; }
  bool closed() const { return closed_; }
  int num_faces() const { return tri_.num_triangles(); }

  Vec3 point(int face, double u, double v) const { return patches_[face].point(u, v); }
  PatchDerivatives derivatives(int face, double u, double v) const {
    return patches_[face].derivatives(u, v);
  }
  Vec3 normal(int face, double u, double v) const { return patches_[face].normal(u, v); }
  const BezierTriangle& patch(int face) const { return patches_[face]; }
  const Box3& patch_box(int face) const { return boxes_[face]; }
  const Box3& bbox() const { return bbox_; }
  // The face across edge k of `face` (-1 on the border) and whether that edge is a feature.
  int neighbour(int face, int edge) const { return edges_.neighbour[face][edge]; }
  bool is_feature(int face, int edge) const { return features_.is_feature[face][edge]; }

  const std::vector<FeatureCurve>& feature_curves() const { return features_.curves; }
  // Vertices where feature curves end, meet or turn sharply (ascending).
  const std::vector<int>& corners() const { return features_.corners; }
  // The spec's prescribed vertices (ascending, unique).
  const std::vector<int>& prescribed() const { return prescribed_; }
  // Corners and prescribed vertices: the places a mesh node must take.
  const std::vector<int>& pinned() const { return pinned_; }

  // The surface point nearest to x (accurate to about 1e-12 relative):
  // Newton on the patch of hint_face walking across borders when given,
  // then every patch whose box is nearer than the best found.
  SurfaceHit closest(const Vec3& x, int hint_face = -1) const;
  // The nearest point if it is within `radius` of x, else a hit with face
  // -1: patches farther than that are never searched.
  SurfaceHit closest_within(const Vec3& x, double radius) const;
  // Distance to the surface, negative on the side the normals point away
  // from (inside a closed surface), the sign from the normal at the nearest
  // point (averaged over the patches there when it is on a border or a
  // vertex, so it is right next to creases too).
  double signed_distance(const Vec3& x, int hint_face = -1) const;
  // The same from x's nearest point, found by closest().
  double signed_distance(const Vec3& x, const SurfaceHit& nearest) const;
  // x inside the closed surface; throws std::logic_error for an open one.
  bool inside(const Vec3& x) const;
  // Where the segment (p, q) crosses the surface: a bracketed root of the
  // signed distance along it. None when p and q are on the same side (or
  // where the sign changes only past an open surface's border).
  std::optional<SegmentCrossing> intersect_segment(const Vec3& p, const Vec3& q) const;

 private:
  SurfaceHit walk(const Vec3& x, int face) const;
  Vec3 pseudonormal(const SurfaceHit& h) const;
  // Parameters in face g = neighbour(f, k) of the point with barycentric b
  // on edge k of face f.
  Vec2 across(int f, int k, const Vec3& b) const;

  std::string id_;
  Mesh tri_;
  bool closed_ = false;
  SurfaceEdges edges_;
  SurfaceFeatures features_;
  std::vector<int> prescribed_, pinned_;
  std::vector<BezierTriangle> patches_;
  std::vector<Box3> boxes_;
  Box3 bbox_;
  AabbTree tree_;
  std::vector<Vec3> vertex_normal_;  // angle-weighted patch normals at each vertex
};

inline SmoothSurface build_smooth_surface(const SurfaceSpec& spec) { return SmoothSurface(spec); }

}  // namespace ralign
