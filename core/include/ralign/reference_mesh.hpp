// What every run on one mesh shares, built once: the checked and
// consistently oriented mesh, its topology, the element size at each node,
// the straight boundary lines boundary nodes may move along, the mesh's own
// quality, and a point locator. Nothing here changes after construction.
#pragma once

#include <vector>

#include "ralign/alignment_state.hpp"
#include "ralign/mesh.hpp"
#include "ralign/options.hpp"
#include "ralign/point_location.hpp"
#include "ralign/quality.hpp"
#include "ralign/topology.hpp"

namespace ralign {

struct ReferenceMesh {
  Mesh mesh;  // oriented consistently
  Topology topo;
  std::vector<double> node_size;         // #V: mean length of the edges at each node
  std::vector<Vec2> boundary_direction;  // #V: unit direction of a straight boundary, else 0
  std::vector<double> triangle_quality;  // #T: mean ratio (on a surface in 3-D, unsigned)
  QualitySummary quality;
  int inverted = 0;    // triangles inverted in the plane (0 on a surface)
  bool planar = true;  // every node at z = 0
  TriangleLocator locator;

  // Throws MeshError when the mesh fails check_mesh.
  explicit ReferenceMesh(Mesh m);
  int num_nodes() const { return mesh.num_nodes(); }
};

// Mean length of the edges at each node.
std::vector<double> node_sizes(const Mesh& mesh, const Topology& topo);

// The cold start: reference positions; boundary nodes fixed, or moving
// along straight boundaries with options.slide_boundary; on a surface
// boundary and feature nodes (options.feature_angle) fixed.
AlignmentState reference_state(const ReferenceMesh& ref, const AlignOptions& options);

}  // namespace ralign
