// The element types of Gmsh and VTK that the readers know by name, with
// their dimension and node count: for messages, for node-count checks and
// for the dimension of an MSH 2.2 element's entity.
#pragma once

#include <string>

#include "raw_mesh.hpp"

namespace ralign::io::detail {

constexpr int kGmshTriangle = 2;
constexpr int kGmshTetrahedron = 4;
constexpr int kVtkTriangle = 5;
constexpr int kVtkTetrahedron = 10;

struct ElementType {
  int type;
  const char* name;  // "2-node line"
  int dim;
  int nodes;  // 0: any number (VTK poly-vertex, poly-line, polygon)
};

// nullptr for a type the table does not hold.
const ElementType* gmsh_type(int type);
const ElementType* vtk_type(int type);
ElementKind gmsh_kind(int type);
ElementKind vtk_kind(int type);
// "Gmsh type 1 (2-node line)", "VTK type 3 (line)", "Gmsh type 99".
std::string type_label(ElementTypes family, int type);

}  // namespace ralign::io::detail
