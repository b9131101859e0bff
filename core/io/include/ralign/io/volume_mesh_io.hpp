// Reading and writing tetrahedral meshes, the sibling of mesh_io.hpp for
// 3-D: the same formats but OBJ and OFF (which hold no tetrahedra), the same
// extension rules, the same extras. A file with tetrahedra is a volume
// mesh; its triangles, lines and points are then boundary or tagged
// elements (MeshExtras::other_elements), not the mesh.
//
// Element types read as tetrahedra: Gmsh type 4 (4-node), VTK type 10.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "ralign/io/mesh_extras.hpp"
#include "ralign/io/mesh_io.hpp"
#include "ralign/tet_mesh.hpp"

namespace ralign::io {

struct VolumeReadResult {
  TetMesh mesh;                       // checked (check_tet_mesh), consistently oriented
  std::vector<std::string> warnings;  // elements not in the mesh, inverted tetrahedra
  int flipped = 0;                    // tetrahedra re-oriented for consistency
  int inverted = 0;                   // inverted tetrahedra after orientation
  MeshExtras extras;                  // the rest of the file, for write_mesh
};

// As parse_mesh for tetrahedra. Parse errors name source, line and index;
// check_tet_mesh's first issue is refused as "source:line: <issue>" (the
// line of the tetrahedron it names). Throws MeshError for a file without
// tetrahedra ("no tetrahedra: a triangle mesh") and for OBJ and OFF.
VolumeReadResult parse_volume_mesh(const std::string& text, MeshFormat format,
                                   const std::string& source);
VolumeReadResult read_volume_mesh(const std::string& path);

// Either kind, as the file has it: a ReadResult for a triangle mesh, a
// VolumeReadResult when the file has tetrahedra.
using AnyReadResult = std::variant<ReadResult, VolumeReadResult>;
AnyReadResult parse_any_mesh(const std::string& text, MeshFormat format, const std::string& source);
AnyReadResult read_any_mesh(const std::string& path);
// 2 for a triangle mesh, 3 for a tetrahedral one.
inline int dimension_of(const AnyReadResult& r) {
  return std::holds_alternative<VolumeReadResult>(r) ? 3 : 2;
}

// As write_mesh and format_mesh for triangles; fields are per node and per
// tetrahedron. Throws InputError for .obj and .off.
void write_mesh(const std::string& path, const TetMesh& mesh, const MeshFields& fields = {},
                const MeshExtras& extras = {});
std::string format_mesh(const TetMesh& mesh, MeshFormat format, const MeshFields& fields = {},
                        const MeshExtras& extras = {});

}  // namespace ralign::io
