// Taking the mesh's own elements (triangles, or tetrahedra) out of what a
// reader found; every other element stays in the extras for the writer.
#pragma once

#include <string>
#include <vector>

#include "raw_mesh.hpp"

namespace ralign::io::detail {

struct MeshElements {
  std::vector<int> nodes;  // #elements * arity, as the file gives them
  std::vector<int> lines;  // the line of each (0 when unknown)
};

// Elements of kind `mesh_kind` (`arity` nodes each; the reader checked the
// count) become the mesh, in file order; the rest go to
// raw.extras.other_elements with their positions, tags and entities, and
// the mesh's Gmsh tags to raw.extras.gmsh.element_*. In MSH 2.2, a mesh
// element repeated in the same entity is the copy Gmsh writes for each more
// physical group, and stays an other element. One warning a type left out
// of the mesh, e.g. "a.msh: 2 elements of Gmsh type 1 (2-node line) are not
// part of the triangle mesh; an MSH output keeps them"; `noun` names the
// mesh ("triangle mesh"), and without `kept` the warning says "ignored".
MeshElements split_elements(RawMesh& raw, ElementKind mesh_kind, int arity,
                            const std::string& source, std::vector<std::string>& warnings,
                            const char* noun, bool kept = true);

}  // namespace ralign::io::detail
