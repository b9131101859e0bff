// An SVG picture of a tetrahedral mesh cut by a plane, the 3-D sibling of
// svg_picture.hpp, written as plain text:
//   - the section of every tetrahedron the plane cuts (a triangle or a
//     quadrilateral), shaded by the tetrahedron's quality (dark red at 0,
//     through orange, to light yellow at 1; inverted ones dark purple and
//     outlined, as their sections are often slivers), with its edges in grey
//     and a colour bar below;
//   - the interfaces' traces: each surface's triangles cut by the plane, as
//     bold segments, one colour a surface, named in the legend;
//   - the domain's outline: the plane's cut through the mesh's boundary faces;
//   - the caller's title, and a line with the plane and the cut's figures.
// The plane is seen from the side its normal points to, its "up" the
// projection of z (of y when the normal is nearly z); small arrows say which
// way the world's axes run.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "ralign/mesh.hpp"
#include "ralign/tet_mesh.hpp"
#include "ralign/types.hpp"

namespace ralign::cli {

// The points x with (x - origin) . normal = 0; normal need not be unit.
struct CutPlane {
  Vec3 origin = Vec3(0.5, 0.5, 0.5);
  Vec3 normal = Vec3::UnitZ();
};

struct CutSurface {
  std::string id;             // named in the legend
  const Mesh& triangulation;  // 3-D vertices and triangles (the input's, or a finer sampling)
};

struct CutPicture {
  const TetMesh& mesh;                      // positions and tetrahedra to cut
  const std::vector<double>& quality;       // #T signed mean ratio of each tetrahedron
  const std::vector<CutSurface>& surfaces;  // traced where the plane cuts them
  CutPlane plane;
  std::string title;  // first line above the picture
};

// The section of tetrahedron t by the plane: 3 or 4 corners in order round
// it, or none (the plane misses it, or only touches a corner or an edge). A
// corner on the plane counts as above it, so of two tetrahedra sharing a
// face in the plane exactly one has that face as its section.
std::vector<Vec3> tet_section(const TetMesh& mesh, int t, const CutPlane& plane);

// Where the plane cuts a triangulation: one segment a triangle it crosses
// (same rule; an edge in the plane once). A point on an edge is computed from
// the edge's lower-indexed end, so neighbouring triangles' segments share
// their ends exactly.
std::vector<std::array<Vec3, 2>> plane_trace(const Mesh& triangulation, const CutPlane& plane);

// The domain's outline on the plane: plane_trace of the mesh's boundary faces.
std::vector<std::array<Vec3, 2>> boundary_trace(const TetMesh& mesh, const CutPlane& plane);

// The fill of a section of quality q (#rrggbb).
std::string tet_quality_colour(double q);

// std::invalid_argument when quality does not have one value a tetrahedron.
std::string cut_picture_svg(const CutPicture& picture);
// As cut_picture_svg into a file; std::runtime_error naming the path on failure.
void write_cut_svg_file(const std::string& path, const CutPicture& picture);

}  // namespace ralign::cli
