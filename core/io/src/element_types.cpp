#include "element_types.hpp"

#include <algorithm>
#include <iterator>

namespace ralign::io::detail {

namespace {

// Gmsh's GmshDefines.h (MSH_*), the linear and the common high-order ones.
constexpr ElementType kGmsh[] = {
    {1, "2-node line", 1, 2},
    {2, "3-node triangle", 2, 3},
    {3, "4-node quadrangle", 2, 4},
    {4, "4-node tetrahedron", 3, 4},
    {5, "8-node hexahedron", 3, 8},
    {6, "6-node prism", 3, 6},
    {7, "5-node pyramid", 3, 5},
    {8, "3-node line", 1, 3},
    {9, "6-node triangle", 2, 6},
    {10, "9-node quadrangle", 2, 9},
    {11, "10-node tetrahedron", 3, 10},
    {12, "27-node hexahedron", 3, 27},
    {13, "18-node prism", 3, 18},
    {14, "14-node pyramid", 3, 14},
    {15, "point", 0, 1},
    {16, "8-node quadrangle", 2, 8},
    {17, "20-node hexahedron", 3, 20},
    {18, "15-node prism", 3, 15},
    {19, "13-node pyramid", 3, 13},
    {20, "9-node triangle", 2, 9},
    {21, "10-node triangle", 2, 10},
    {22, "12-node triangle", 2, 12},
    {23, "15-node triangle", 2, 15},
    {24, "15-node triangle", 2, 15},
    {25, "21-node triangle", 2, 21},
    {26, "4-node line", 1, 4},
    {27, "5-node line", 1, 5},
    {28, "6-node line", 1, 6},
    {29, "20-node tetrahedron", 3, 20},
    {30, "35-node tetrahedron", 3, 35},
    {31, "56-node tetrahedron", 3, 56},
    {92, "64-node hexahedron", 3, 64},
    {93, "125-node hexahedron", 3, 125},
};

// vtkCellType.h, the linear and quadratic cells.
constexpr ElementType kVtk[] = {
    {1, "vertex", 0, 1},
    {2, "poly-vertex", 0, 0},
    {3, "line", 1, 2},
    {4, "poly-line", 1, 0},
    {5, "triangle", 2, 3},
    {6, "triangle strip", 2, 0},
    {7, "polygon", 2, 0},
    {8, "pixel", 2, 4},
    {9, "quad", 2, 4},
    {10, "tetra", 3, 4},
    {11, "voxel", 3, 8},
    {12, "hexahedron", 3, 8},
    {13, "wedge", 3, 6},
    {14, "pyramid", 3, 5},
    {21, "quadratic edge", 1, 3},
    {22, "quadratic triangle", 2, 6},
    {23, "quadratic quad", 2, 8},
    {24, "quadratic tetra", 3, 10},
    {25, "quadratic hexahedron", 3, 20},
};

template <std::size_t N>
const ElementType* find(const ElementType (&table)[N], int type) {
  auto it = std::find_if(std::begin(table), std::end(table),
                         [type](const ElementType& t) { return t.type == type; });
  return it == std::end(table) ? nullptr : it;
}

}  // namespace

const ElementType* gmsh_type(int type) { return find(kGmsh, type); }
const ElementType* vtk_type(int type) { return find(kVtk, type); }

ElementKind gmsh_kind(int type) {
  if (type == kGmshTriangle) return ElementKind::Triangle;
  if (type == kGmshTetrahedron) return ElementKind::Tetrahedron;
  return ElementKind::Other;
}

ElementKind vtk_kind(int type) {
  if (type == kVtkTriangle) return ElementKind::Triangle;
  if (type == kVtkTetrahedron) return ElementKind::Tetrahedron;
  return ElementKind::Other;
}

std::string type_label(ElementTypes family, int type) {
  const bool gmsh = family == ElementTypes::Gmsh;
  const ElementType* t = gmsh ? gmsh_type(type) : vtk_type(type);
  std::string label = std::string(gmsh ? "Gmsh" : "VTK") + " type " + std::to_string(type);
  return t ? label + " (" + t->name + ")" : label;
}

}  // namespace ralign::io::detail
