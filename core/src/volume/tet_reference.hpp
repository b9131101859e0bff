// What every 3-D run on one tetrahedral mesh shares, built once: the
// checked and consistently oriented mesh, its topology, the element size at
// each node, how each boundary node may move, and the mesh's own quality.
// Nothing here changes after construction. The sibling of state/
// reference_mesh.hpp for tetrahedra.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/tet_topology.hpp"
#include "ralign/quality.hpp"
#include "ralign/tet_mesh.hpp"
#include "ralign/tuning.hpp"

namespace ralign {

// How a node of the domain's boundary moves when the boundary slides: in
// the plane of a flat boundary region, along the line where two such
// regions meet (a feature edge of the domain), or not at all (a corner, a
// curved wall).
struct BoundaryMotion {
  enum class Kind : std::uint8_t { Interior, Fixed, Plane, Line };
  Kind kind = Kind::Interior;
  Vec3 point = Vec3::Zero();  // on the plane or line: the node's reference position
  Vec3 dir = Vec3::Zero();    // the plane's unit normal, or the line's unit direction
};

// The point of the plane or line nearest to x (x itself inside the domain
// or at a fixed node).
Vec3 onto(const BoundaryMotion& b, const Vec3& x);

struct TetReference {
  TetMesh mesh;  // oriented consistently
  int flipped = 0;
  TetTopology topo;
  std::vector<double> node_size;         // #V: mean length of the edges at each node
  std::vector<double> reach;             // #V: the longest edge at each node
  std::vector<BoundaryMotion> boundary;  // #V
  std::vector<double> tet_quality;       // #T: signed mean ratio
  QualitySummary quality;
  int inverted = 0;
  double mean_edge = 0;

  // Throws MeshError when the mesh fails check_tet_mesh. Boundary regions
  // are split where the boundary turns by more than
  // tuning.boundary_corner_angle.
  explicit TetReference(TetMesh m, const Tuning& tuning = {});
  int num_nodes() const { return mesh.num_nodes(); }
};

}  // namespace ralign
