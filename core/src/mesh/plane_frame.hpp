// Planes in space: an orthonormal frame of one (the curves' plane P of
// section 2, a node's tangent plane, the plane a plane mesh lies in), and
// the plane a mesh lies in, if it lies in one.
#pragma once

#include <optional>

#include "ralign/mesh.hpp"

namespace ralign {

// An orthonormal frame of a plane: origin, in-plane axes e1, e2, normal n.
struct PlaneFrame {
  Vec3 origin{0, 0, 0}, e1{1, 0, 0}, e2{0, 1, 0}, n{0, 0, 1};

  // The axes of a plane with normal +z are x and y.
  static PlaneFrame at(const Vec3& origin, const Vec3& normal);
  Vec2 to_plane(const Vec3& x) const { return {(x - origin).dot(e1), (x - origin).dot(e2)}; }
  Vec3 to_space(const Vec2& q) const { return origin + q.x() * e1 + q.y() * e2; }
};

// The plane a mesh lies in: every node of a triangle within `tolerance`
// times the mean edge length of it (nodes in no triangle do not count, as
// in is_planar). Its normal is the triangles' summed area normal, so that
// a consistently oriented mesh turns counter-clockwise in its frame; its
// origin is the point of the plane nearest the origin of space. A mesh in
// the plane z = c, counter-clockwise in xy, gets the horizontal frame of
// that plane. None for a mesh that is not flat (a surface), or whose area
// normal vanishes.
std::optional<PlaneFrame> plane_of(const Mesh& mesh, double tolerance);

}  // namespace ralign
