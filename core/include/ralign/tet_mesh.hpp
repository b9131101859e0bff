// The tetrahedral mesh: node positions and tetrahedra as node-index
// quadruples, the sibling of Mesh (mesh.hpp) for 3-D. Node and tetrahedron
// order are the caller's and are never changed by the core.
//
// A tetrahedron (a, b, c, d) is positively oriented when its signed volume
// (b - a) . ((c - a) x (d - a)) / 6 is positive (Gmsh's and VTK's
// convention).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "ralign/mesh.hpp"
#include "ralign/types.hpp"

namespace ralign {

using Tet = std::array<int, 4>;

struct TetMesh {
  std::vector<Vec3> nodes;  // #V positions
  std::vector<Tet> tets;    // #T index quadruples into nodes

  int num_nodes() const { return static_cast<int>(nodes.size()); }
  int num_tets() const { return static_cast<int>(tets.size()); }
};

// Structural checks a reader must pass before a tetrahedral mesh is used,
// as check_mesh for triangles: at least one tetrahedron, indices in range,
// finite coordinates of magnitude at most kMaxCoordinate, no degenerate
// (repeated vertex or zero-volume) tetrahedron, no repeated tetrahedron, no
// face shared by more than two tetrahedra, and an orientable mesh. A node in
// no tetrahedron is accepted and stays fixed. Returns the first few issues
// (empty = valid); MeshIssue::index is a tetrahedron index (a node index
// for NonFinite and TooLarge).
std::vector<MeshIssue> check_tet_mesh(const TetMesh& mesh, int max_issues = 10);

// Orients tetrahedra consistently across shared faces (per connected
// component), choosing for each component the orientation that makes its
// total signed volume positive. Returns the number of tetrahedra whose
// vertex order was changed (two vertices swapped). After this, a
// tetrahedron with negative volume is inverted (tangled), not misoriented.
int orient_consistently(TetMesh& mesh);

// Signed volume of tetrahedron t.
double signed_volume(const TetMesh& mesh, int t);

// Number of tetrahedra with signed volume <= 0.
int count_inverted(const TetMesh& mesh);

}  // namespace ralign
