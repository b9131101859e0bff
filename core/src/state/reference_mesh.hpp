// What every run on one mesh shares, built once: the checked and
// consistently oriented mesh, its topology, the element size at each node,
// the boundary loops boundary nodes move along, the mesh's own quality,
// and a point locator. Nothing here changes after construction.
#pragma once

#include <vector>

#include "mesh/boundary.hpp"
#include "mesh/point_location.hpp"
#include "mesh/topology.hpp"
#include "ralign/alignment_state.hpp"
#include "ralign/mesh.hpp"
#include "ralign/options.hpp"
#include "ralign/quality.hpp"

namespace ralign {

struct ReferenceMesh {
  Mesh mesh;  // oriented consistently
  Topology topo;
  std::vector<double> node_size;  // #V: mean length of the edges at each node
  Boundary boundary;              // its loops (plane meshes; a surface's boundary stays fixed)
  std::vector<double> triangle_quality;  // #T: mean ratio (on a surface in 3-D, unsigned)
  QualitySummary quality;
  int inverted = 0;    // triangles inverted in the plane (0 on a surface)
  bool planar = true;  // every node at z = 0
  TriangleLocator locator;

  // Throws MeshError when the mesh fails check_mesh. The boundary's corners
  // are turns sharper than tuning.boundary_corner_angle.
  explicit ReferenceMesh(Mesh m, const Tuning& tuning = {});
  int num_nodes() const { return mesh.num_nodes(); }
};

// Mean length of the edges at each node.
std::vector<double> node_sizes(const Mesh& mesh, const Topology& topo);

// The role node v goes back to when it leaves a curve: free inside, fixed
// or moving along its loop (options.slide_boundary, not a corner) on the
// boundary of a plane mesh; fixed for a node in no triangle. (A surface's boundary and feature
// nodes are fixed from the start and never join a curve.)
NodeRole rest_role(const ReferenceMesh& ref, const AlignOptions& options, int v);

// The cold start: reference positions; boundary nodes fixed, or with
// options.slide_boundary moving along their loop (corners stay); on a
// surface boundary and feature nodes (options.feature_angle) fixed.
AlignmentState reference_state(const ReferenceMesh& ref, const AlignOptions& options);

}  // namespace ralign
