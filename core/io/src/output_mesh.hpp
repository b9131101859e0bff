// A triangle or tetrahedral mesh as the writers see it: its nodes and its
// elements flat, each in the vertex order the file gave it (MeshExtras::
// reoriented undone), and the order of the file's elements, the mesh's
// and the others', that the writers reproduce.
#pragma once

#include <cstddef>
#include <vector>

#include "ralign/io/mesh_extras.hpp"
#include "ralign/types.hpp"

namespace ralign::io::detail {

struct OutputMesh {
  const std::vector<Vec3>& nodes;
  int arity;               // 3 triangles, 4 tetrahedra
  std::vector<int> cells;  // #elements * arity, as given

  std::size_t count() const { return cells.size() / arity; }
  const int* cell(std::size_t e) const { return cells.data() + e * arity; }
  int dim() const { return arity - 1; }
  int gmsh_type() const { return arity == 3 ? 2 : 4; }
  int vtk_type() const { return arity == 3 ? 5 : 10; }
};

// `flat`: the mesh's elements as the core holds them (oriented). Throws
// std::invalid_argument when a re-oriented record does not name an element
// of the mesh or its nodes are not that element's.
OutputMesh output_mesh(const std::vector<Vec3>& nodes, int arity, std::vector<int> flat,
                       const MeshExtras& extras);

// One element of the file in file order: a mesh element (its index) or
// extras.other_elements[index].
struct FileSlot {
  bool other;
  std::size_t index;
};
// The file's elements in order; `others` false leaves the other elements
// out (a format of another family). Throws std::invalid_argument when the
// others' positions are not ascending within the file.
std::vector<FileSlot> file_order(std::size_t mesh_elements, const MeshExtras& extras, bool others);

// True when the extras' other elements use this numbering (they are kept).
inline bool keeps_others(const MeshExtras& extras, ElementTypes family) {
  return extras.element_types == family && !extras.other_elements.empty();
}

}  // namespace ralign::io::detail
