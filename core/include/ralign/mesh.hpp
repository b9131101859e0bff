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
  enum class Kind { NoTriangles, IndexOutOfRange, NonFinite, Degenerate, Repeated, NonManifold };
  Kind kind;
  int index;            // triangle index (node index for NonFinite)
  std::string message;  // names the kind and the index
};

// Structural checks a reader must pass before a mesh is used: at least one
// triangle, indices in range, finite coordinates, no degenerate (repeated
// vertex or zero-area) triangle, no repeated triangle, no edge shared by
// more than two triangles. Returns the first few issues (empty = valid).
std::vector<MeshIssue> check_mesh(const Mesh& mesh, int max_issues = 10);

// True when every node has z == 0 (the plane case).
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
