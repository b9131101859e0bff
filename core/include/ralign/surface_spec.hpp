// An interior surface as a user gives it (the surface document): a
// triangulation through points of the surface, the sibling of CurveSpec
// (curve_spec.hpp) for tetrahedral meshes. The mesh is aligned to the
// smooth surface through the triangulation's vertices, not to its facets.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "ralign/mesh.hpp"
#include "ralign/types.hpp"

namespace ralign {

struct SurfaceSpec {
  std::string id;  // unique within a document
  // The triangulation: vertices and triangles (consistently oriented or
  // not; an open surface has a border, a closed one none).
  Mesh triangulation;
  // Edges whose two triangles meet at a dihedral angle above this
  // (degrees) are sharp features: the smooth surface is creased there, and
  // mesh edges interpolate them as curves.
  double feature_angle = 40.0;
  // Further feature edges, as pairs of triangulation vertex indices.
  std::vector<std::array<int, 2>> feature_edges;
  // Vertex indices a mesh node must sit exactly on (besides the corners
  // where feature curves meet, which are prescribed by themselves).
  std::vector<int> prescribed;
};

struct SurfaceDocument {
  std::vector<SurfaceSpec> surfaces;
  long step = 0;    // streams only
  double time = 0;  // streams only
};

}  // namespace ralign
