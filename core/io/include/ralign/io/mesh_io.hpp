// Reading and writing meshes by file extension. Every reader returns the
// same ralign::Mesh, checked (check_mesh) and consistently oriented, with
// node and triangle order as in the file.
//
// Formats read: Gmsh MSH 4.1 and 2.2 ASCII (element type 2 triangles; other
// element types skipped with one warning a type), legacy VTK ASCII POLYDATA
// (POLYGONS, all triangles) and UNSTRUCTURED_GRID (type 5 cells; other cell
// types skipped with a warning), VTU with ASCII DataArrays, OBJ (triangle
// faces; "a/b/c" forms and negative indices), OFF. Binary files are refused.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "ralign/mesh.hpp"

namespace ralign::io {

enum class MeshFormat { Gmsh, Vtk, Vtu, Obj, Off };

// By extension: .msh -> Gmsh, .vtk -> Vtk, .vtu -> Vtu, .obj -> Obj, .off -> Off
// (case-insensitive). Throws InputError for an unknown or missing extension.
MeshFormat format_from_path(const std::string& path);
// "msh", "gmsh", "vtk", "vtu", "obj", "off" (case-insensitive). Throws InputError.
MeshFormat format_from_name(const std::string& name);

struct ReadResult {
  Mesh mesh;
  std::vector<std::string> warnings;  // e.g. skipped Gmsh line elements, inverted triangles
  int flipped = 0;                    // triangles re-oriented for consistency
  int inverted = 0;                   // inverted triangles after orientation
};

// Parses text in the given format; `source` names it in messages
// ("grid.msh:123: ..."). Throws MeshError naming source, line and index for
// a parse error (including NaN/inf coordinates and references to missing
// nodes), and MeshError "source: <issue>" for the first check_mesh issue.
ReadResult parse_mesh(const std::string& text, MeshFormat format, const std::string& source);
// As parse_mesh with the path as source; also throws MeshError when the file
// cannot be opened, InputError for an unknown extension.
ReadResult read_mesh(const std::string& path);

// Per-node and per-triangle scalar fields written where the format allows
// (VTU, VTK; legacy VTK names have whitespace replaced by '_').
struct MeshFields {
  std::vector<std::pair<std::string, std::vector<double>>> point_data;
  std::vector<std::pair<std::string, std::vector<double>>> cell_data;
};

// Writes by extension (.vtu, .vtk, .msh (4.1), .obj, .off), coordinates with
// 17 significant digits (they read back bit-identical), nodes and triangles
// in mesh order. Throws std::invalid_argument for a field without a name or
// whose size is not #nodes / #triangles, InputError for an unknown
// extension, std::runtime_error naming the path when the file cannot be written.
void write_mesh(const std::string& path, const Mesh& mesh, const MeshFields& fields = {});
std::string format_mesh(const Mesh& mesh, MeshFormat format, const MeshFields& fields = {});

}  // namespace ralign::io
