// Reading and writing triangle meshes by file extension. Every reader
// returns the same ralign::Mesh, checked (check_mesh) and consistently
// oriented, with node and triangle order as in the file, and what else the
// file held (MeshExtras), which the writers take back. Tetrahedral meshes:
// volume_mesh_io.hpp, the same formats but OBJ and OFF.
//
// Formats read: Gmsh MSH 4.1 and 2.2 ASCII (element type 2 triangles; other
// element types kept in the extras with one warning a type), legacy VTK
// ASCII POLYDATA (POLYGONS, all triangles) and UNSTRUCTURED_GRID (type 5
// cells; other cell types kept with a warning), VTU with ASCII DataArrays,
// OBJ (triangle faces; "a/b/c" forms and negative indices), OFF. Binary
// files are refused, and so is a file with tetrahedra (a volume mesh).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "ralign/io/mesh_extras.hpp"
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
  std::vector<std::string> warnings;  // e.g. Gmsh line elements not in the mesh, inverted triangles
  int flipped = 0;                    // triangles re-oriented for consistency
  int inverted = 0;                   // inverted triangles after orientation
  MeshExtras extras;                  // the rest of the file, for write_mesh
};

// Parses text in the given format; `source` names it in messages
// ("grid.msh:123: ..."). Throws MeshError naming source, line and index for
// a parse error (including NaN/inf coordinates and references to missing
// nodes), and MeshError "source: <issue>" for the first check_mesh issue;
// MeshError for a file with tetrahedra ("a volume mesh": read_volume_mesh).
ReadResult parse_mesh(const std::string& text, MeshFormat format, const std::string& source);
// As parse_mesh with the path as source; also throws MeshError when the file
// cannot be opened, InputError for an unknown extension.
ReadResult read_mesh(const std::string& path);

// Per-node and per-element (triangle or tetrahedron) scalar fields written
// where the format allows (VTU, VTK; legacy VTK names have whitespace
// replaced by '_'): ralign's own, beside the input's data in MeshExtras.
struct MeshFields {
  std::vector<std::pair<std::string, std::vector<double>>> point_data;
  std::vector<std::pair<std::string, std::vector<double>>> cell_data;
};

// Writes by extension (.vtu, .vtk, .msh, .obj, .off), coordinates with 17
// significant digits (they read back bit-identical), nodes and triangles in
// mesh order, each triangle in the vertex order `extras` says the file gave
// it. With the extras of the file read:
//   MSH  in the version read (4.1 without extras), with the physical names,
//        entities, node and element tags, the other elements (boundary
//        lines, points) at their places, and the sections not read;
//   VTU, VTK  the other cells at their places and the input's point and cell
//        data beside `fields` (an input array named as a field is replaced).
// unwritten_extras says what a format leaves out. Throws
// std::invalid_argument for a field without a name or whose size is not
// #nodes / #triangles, and for extras that do not fit the mesh; InputError
// for an unknown extension; std::runtime_error naming the path when the
// file cannot be written.
void write_mesh(const std::string& path, const Mesh& mesh, const MeshFields& fields = {},
                const MeshExtras& extras = {});
std::string format_mesh(const Mesh& mesh, MeshFormat format, const MeshFields& fields = {},
                        const MeshExtras& extras = {});

// What writing `extras` in `format` leaves out or replaces, a sentence each
// (empty when the output keeps everything): physical groups in a VTU, point
// data in an MSH, an input array replaced by a field of the same name, ...
std::vector<std::string> unwritten_extras(const MeshExtras& extras, MeshFormat format,
                                          const MeshFields& fields = {});

}  // namespace ralign::io
