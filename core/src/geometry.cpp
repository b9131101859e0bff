#include "ralign/geometry.hpp"

#include <cmath>

#include "plane_geometry.hpp"
#include "surface_geometry.hpp"

namespace ralign {

std::unique_ptr<Geometry> make_geometry(const ReferenceMesh& ref, const CurvePlane& plane,
                                        const Tuning& tuning) {
  const Vec3 n = plane.normal.normalized();
  const bool tilted = std::abs(n.x()) > 1e-12 || std::abs(n.y()) > 1e-12;
  if (ref.planar && !tilted) return std::make_unique<PlaneGeometry>(ref, tuning);
  return std::make_unique<SurfaceGeometry>(ref, PlaneFrame::from(plane), tuning);
}

}  // namespace ralign
