// Reading and writing meshes by file extension. Every reader returns the
// same ralign::Mesh, checked (check_mesh) and consistently oriented, with
// node and triangle order as in the file.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "ralign/mesh.hpp"

namespace ralign::io {

enum class MeshFormat { Gmsh, Vtk, Vtu, Obj, Off };

// By extension: .msh -> Gmsh, .vtk -> Vtk, .vtu -> Vtu, .obj -> Obj, .off -> Off.
// Throws InputError for an unknown extension.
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
// ("grid.msh:123: ..."). Throws MeshError naming source, line and index.
ReadResult parse_mesh(const std::string& text, MeshFormat format, const std::string& source);
ReadResult read_mesh(const std::string& path);

// Per-node and per-triangle scalar fields written where the format allows (VTU, VTK).
struct MeshFields {
  std::vector<std::pair<std::string, std::vector<double>>> point_data;
  std::vector<std::pair<std::string, std::vector<double>>> cell_data;
};

// Writes by extension (.vtu, .vtk, .msh (4.1), .obj), coordinates with 17
// significant digits, nodes and triangles in mesh order. Throws InputError
// for an unknown extension, std::runtime_error when the file cannot be written.
void write_mesh(const std::string& path, const Mesh& mesh, const MeshFields& fields = {});
std::string format_mesh(const Mesh& mesh, MeshFormat format, const MeshFields& fields = {});

}  // namespace ralign::io
