// The checks a surface document's surface passes before a smooth surface is
// built from it: throws MeshError "surface '<id>': ..." naming the triangle,
// vertex or edge.
#pragma once

#include "ralign/surface_spec.hpp"

namespace ralign {

// The triangulation passes check_mesh (triangles, indices in range, finite
// coordinates, no degenerate or repeated triangle, no edge in more than two
// triangles, orientable); every vertex in a triangle has one fan (its
// triangles do not meet only at it); the feature angle is in [0, 180];
// every explicit feature edge is an edge of the triangulation; every
// prescribed vertex is in a triangle.
void check_surface(const SurfaceSpec& spec);

}  // namespace ralign
