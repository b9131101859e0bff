// Vertex normals of a surface triangulation, one per smooth sector: the
// faces around a vertex split by its feature edges into sectors, each with
// its own normal, so that a PN surface is creased exactly along features.
#pragma once

#include <array>
#include <vector>

#include "surfaces/pn_triangle.hpp"
#include "surfaces/surface_features.hpp"

namespace ralign {

// The unit normal of each face corner (3 f + i): the angle-weighted normal
// (Thurmer and Wuthrich, 1998) of the corner's sector, then made
// perpendicular to the feature edges bounding the sector, whose border
// cubics (feature_controls[f][k], feature edges only, from vertex k+1 to
// k+2) are fixed by the feature curves: their tangents at the vertex then
// lie in the tangent plane every patch of the sector has there.
std::vector<Vec3> sector_normals(const Mesh& tri, const SurfaceEdges& edges,
                                 const SurfaceFeatures& features,
                                 const std::vector<std::array<EdgeControls, 3>>& feature_controls);

}  // namespace ralign
