// Interior surfaces as users give them: triangulations in 3-D read from
// OBJ, OFF, STL (ASCII and binary) and the triangles of MSH, VTK and VTU
// files. A surface is not a plane mesh: it may be closed or open, and what
// it must be is checked here (check_surface), not by check_mesh.
//
// Vertex numbering is the file's (STL, which has none, numbers its merged
// vertices by first appearance), so that feature_edges and prescribed
// indices of a surface document mean what the user sees in the file; a
// vertex in no triangle is therefore kept, and ignored.
#pragma once

#include <string>
#include <vector>

#include "ralign/mesh.hpp"

namespace ralign::io {

enum class SurfaceFormat { Obj, Off, Stl, Gmsh, Vtk, Vtu };

// By extension: .obj .off .stl .msh .vtk .vtu (case-insensitive). InputError otherwise.
SurfaceFormat surface_format_from_path(const std::string& path);

struct SurfaceReadResult {
  Mesh surface;  // checked (check_surface) and oriented (orient_surface)
  std::vector<std::string>
      warnings;               // merged STL corners, flips, unused vertices, skipped elements
  int flipped = 0;            // triangles orient_surface reversed
  int merged = 0;             // STL: facet corners that became a shared vertex
  int unused = 0;             // vertices in no triangle
  int components = 0;         // connected pieces (across shared edges)
  int closed_components = 0;  // pieces without a border
};

// Parses bytes (binary STL is bytes) in the given format; `source` names it
// in messages. Throws MeshError naming source, line (or STL facet) and
// index for a parse error, and "source:line: <issue>" for check_surface's
// first issue; MeshError for a file with tetrahedra (a volume mesh).
SurfaceReadResult parse_surface(const std::string& bytes, SurfaceFormat format,
                                const std::string& source);
SurfaceReadResult read_surface(const std::string& path);

// The checks a surface triangulation must pass: at least one triangle,
// indices in range, finite coordinates of magnitude at most kMaxCoordinate,
// no degenerate triangle (a repeated vertex, or an area at most 1e-14 times
// its longest edge squared), no repeated triangle, no edge in more than two
// triangles, no vertex where separate fans of triangles meet (a bowtie), and
// orientable. Returns the first few issues (empty = valid); the index is a
// triangle's (a vertex's for NonFinite and TooLarge).
std::vector<MeshIssue> check_surface(const Mesh& surface, int max_issues = 10);

// Orients the triangles consistently across shared edges, per connected
// piece: a closed piece outward (positive enclosed volume), an open one as
// most of its triangles were given (ties: as its first triangle). Returns
// the number of triangles reversed (their last two vertices swapped).
// Assumes check_surface passed.
int orient_surface(Mesh& surface);

}  // namespace ralign::io
