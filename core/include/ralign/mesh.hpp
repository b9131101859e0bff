// The triangle mesh: node positions (3-D storage; a plane mesh has z = 0)
// and triangles as node-index triples. Node and triangle order are the
// caller's and are never changed by the core.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "ralign/types.hpp"

namespace ralign {

using Triangle = std::array<int, 3>;

struct Mesh {
  std::vector<Vec3> nodes;          // #V positions
  std::vector<Triangle> triangles;  // #F index triples into nodes

  int num_nodes() const { return static_cast<int>(nodes.size()); }
  int num_triangles() const { return static_cast<int>(triangles.size()); }
  Vec2 xy(int i) const { return nodes[i].head<2>(); }
};

// A mesh problem found by check_mesh, with the index it concerns.
struct MeshIssue {
  enum class Kind {
    NoTriangles,
    IndexOutOfRange,
    NonFinite,
    TooLarge,
    Degenerate,
    Repeated,
    NonManifold,
    NonOrientable
  };
  Kind kind;
  int index;            // triangle index (node index for NonFinite and TooLarge)
  std::string message;  // names the kind and the index
};

// Structural checks a reader must pass before a mesh is used: at least one
// triangle, indices in range, finite coordinates of magnitude at most
// kMaxCoordinate, no degenerate (repeated vertex or zero-area) triangle, no
// repeated triangle, no edge shared by more than two triangles, and an
// orientable mesh (no Moebius strip: orient_consistently can then orient
// every triangle alike). Returns the first few issues (empty = valid).
//
// A node that belongs to no triangle (a Gmsh geometry point, a vertex an
// OBJ file lists but no face uses) is accepted, because node numbering is
// the caller's and must be kept: such a node is fixed, never moves and
// never lies on a curve, on a plane mesh and on a surface mesh alike, and it
// does not count in is_planar. Its coordinates are checked like any other.
std::vector<MeshIssue> check_mesh(const Mesh& mesh, int max_issues = 10);

// "a coordinate of magnitude M, above 1e+30: ...": why a node or a curve
// point whose largest coordinate magnitude M passes kMaxCoordinate is refused.
std::string coordinate_too_large(double magnitude);

// True when every node of a triangle has z == 0 (the plane case).
bool is_planar(const Mesh& mesh);

// Orients triangles consistently across shared edges (per connected
// component), choosing for each component the orientation that makes its
// total signed area in the xy-plane positive. Returns the number of
// triangles whose vertex order was flipped. After this, a triangle with
// negative signed area is inverted (tangled), not misoriented.
int orient_consistently(Mesh& mesh);

// Signed area of triangle f in the xy-plane.
double signed_area(const Mesh& mesh, int f);

// Number of triangles with signed area <= 0 in the xy-plane.
int count_inverted(const Mesh& mesh);

}  // namespace ralign
