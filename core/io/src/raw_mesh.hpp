// A file's mesh as a reader found it, before the caller's choice of a
// triangle or a tetrahedral mesh: every node and every element in file
// order (compressed rows), with the line each element stands on and, for
// Gmsh, its tag, entity and physical tag. split_elements (element_split.hpp)
// then takes the mesh's elements out and keeps the rest in the extras.
#pragma once

#include <cstddef>
#include <vector>

#include "ralign/io/mesh_extras.hpp"
#include "ralign/types.hpp"

namespace ralign::io::detail {

enum class ElementKind : unsigned char { Triangle, Tetrahedron, Other };

struct RawMesh {
  std::vector<Vec3> nodes;
  std::vector<ElementKind> kind;  // #E
  std::vector<int> type;          // #E, in extras.element_types' numbering
  std::vector<std::size_t> offsets{0};
  std::vector<int> connectivity;  // element e: [offsets[e], offsets[e + 1])
  std::vector<int> line;          // #E, 0 when unknown
  std::vector<long long> tag;     // Gmsh: #E, else empty
  std::vector<int> entity;        // Gmsh: #E (index into extras.gmsh.entities), else empty
  std::vector<int> physical;      // MSH 2.2: #E, else empty
  MeshExtras extras;              // all but the elements: Gmsh's model, VTK's data arrays

  std::size_t size() const { return type.size(); }
  std::size_t count(std::size_t e) const { return offsets[e + 1] - offsets[e]; }
  const int* nodes_of(std::size_t e) const { return connectivity.data() + offsets[e]; }
  bool has(ElementKind k) const;
  // Appends an element whose nodes (already checked indices) were pushed
  // onto `connectivity` since the previous call.
  void close_element(ElementKind k, int element_type, int at_line) {
    kind.push_back(k);
    type.push_back(element_type);
    offsets.push_back(connectivity.size());
    line.push_back(at_line);
  }
};

inline bool RawMesh::has(ElementKind k) const {
  for (ElementKind x : kind)
    if (x == k) return true;
  return false;
}

}  // namespace ralign::io::detail
