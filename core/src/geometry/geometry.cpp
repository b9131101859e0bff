#include "geometry/geometry.hpp"

#include <cmath>

#include "geometry/plane_geometry.hpp"
#include "geometry/surface_geometry.hpp"

namespace ralign {

std::unique_ptr<Geometry> make_geometry(const ReferenceMesh& ref, const CurvePlane& plane,
                                        const Tuning& tuning, Target target) {
  const Vec3 n = plane.normal.normalized();
  const bool tilted = std::abs(n.x()) > 1e-12 || std::abs(n.y()) > 1e-12;
  std::unique_ptr<Geometry> g;
  // A tilted plane mesh gets its curves in its own plane (curves_in_plane).
  if (ref.planar && (ref.frame || !tilted))
    g = std::make_unique<PlaneGeometry>(ref, tuning);
  else
    g = std::make_unique<SurfaceGeometry>(ref, frame_of(plane), tuning);
  g->target = target;
  return g;
}

void add_reference_target(const ReferenceMesh& ref, int f, int v, LocalMesh& out) {
  const Triangle& t = ref.mesh.triangles[f];
  const int k = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
  const Vec3& x = ref.mesh.nodes[v];
  const Vec3 e1 = ref.mesh.nodes[t[(k + 1) % 3]] - x, e2 = ref.mesh.nodes[t[(k + 2) % 3]] - x;
  const Vec3 c = e1.cross(e2);
  // In the plane the sign says whether the reference triangle is inverted.
  const double det_w = ref.planar ? c.z() : c.norm();
  out.add_target(e1.squaredNorm(), e1.dot(e2), e2.squaredNorm(), det_w);
}

}  // namespace ralign
