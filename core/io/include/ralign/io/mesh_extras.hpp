// What a mesh file holds besides the mesh ralign aligns, kept so that a
// solver's file comes back whole: the other elements (boundary
// lines and points, a tetrahedral mesh's boundary triangles, quads) with
// their tags, Gmsh's physical groups, names, entities, node and element
// tags, VTK point and cell data, and the vertex order of every element the
// reader re-oriented. The readers fill it (ReadResult::extras) and the
// writers take it (write_mesh); nothing in the core reads it.
//
// Node indices are the mesh's (0-based, file order); elements of the mesh
// itself are indexed as in Mesh::triangles or TetMesh::tets.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "ralign/types.hpp"

namespace ralign::io {

enum class MshVersion { V22, V41 };

// Which numbering FileElement::type uses.
enum class ElementTypes { None, Gmsh, Vtk };

// An element of the file that is not one of the mesh's own.
struct FileElement {
  int type = 0;            // Gmsh element type (1 line, 15 point, 2 triangle, ...) or VTK cell type
  std::vector<int> nodes;  // node indices, in the file's order
  std::size_t position = 0;  // its index among all the file's elements, the mesh's included
  long long tag = 0;         // Gmsh element tag
  int entity = -1;           // Gmsh: index into GmshExtras::entities, -1 none
  int physical = 0;          // MSH 2.2: the element's own physical tag (0 none)
  // MSH 2.2: the mesh element this one repeats for another physical group
  // (Gmsh writes an element once a group); -1 otherwise. Written back in
  // 2.2; in 4.1 the entity's physical tags say it instead.
  int copy_of = -1;
};

// $PhysicalNames: a physical group's dimension, tag and name.
struct PhysicalName {
  int dim = 0;
  int tag = 0;
  std::string name;
};

// A Gmsh model entity: 4.1's $Entities, or in 2.2 an elementary tag (of the
// dimension of its elements) with the physical tags its elements carry.
struct GmshEntity {
  int dim = 0;
  int tag = 0;
  std::vector<int> physical_tags;
  std::vector<int> bounding;  // 4.1: signed tags of the entities of dim - 1 that bound it
  // 4.1 as read: the bounding box (a point entity's position in lo). The
  // writer recomputes both from the nodes, since the mesh has moved.
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
};

struct GmshExtras {
  MshVersion version = MshVersion::V41;  // read; the MSH writer writes this version
  std::vector<PhysicalName> physical_names;
  std::vector<GmshEntity> entities;
  std::vector<long long> node_tags;     // #V, or empty: tags 1..#V
  std::vector<int> node_entities;       // #V (4.1 node blocks), or empty
  std::vector<long long> element_tags;  // a tag a mesh element, or empty: numbered
  std::vector<int> element_entities;    // an entity index a mesh element, or empty
  std::vector<int> element_physicals;   // MSH 2.2: a physical tag a mesh element, or empty
  // Sections ralign does not read ($NodeData, $Periodic, ...), verbatim from
  // "$Name" to "$EndName", before $Nodes (head) or after (tail), in
  // sections_version: written back only when `version` is still that one.
  std::vector<std::string> head_sections, tail_sections;
  MshVersion sections_version = MshVersion::V41;
};

// A VTU DataArray or legacy VTK attribute: tuple-major values.
struct DataArray {
  std::string name;
  std::string type = "Float64";  // VTU's names: Int8 .. UInt64, Float32, Float64
  int components = 1;
  std::vector<double> values;  // #tuples * components
};

struct MeshExtras {
  std::string source;  // the file read, for messages ("" when made by hand)
  ElementTypes element_types = ElementTypes::None;
  std::vector<FileElement> other_elements;  // in file order (ascending position)
  // Elements the reader re-oriented (orient_consistently), each with its
  // nodes in the file's order (a triangle uses the first 3): writers give
  // every element back as it came.
  struct Reoriented {
    int element = 0;
    std::array<int, 4> nodes{};
  };
  std::vector<Reoriented> reoriented;  // ascending element
  GmshExtras gmsh;
  std::vector<DataArray> point_data;  // a tuple a node
  std::vector<DataArray> cell_data;   // a tuple a file cell (the mesh's and the others), file order
};

}  // namespace ralign::io
