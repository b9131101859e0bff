// What every run on one mesh shares, built once: the checked and
// consistently oriented mesh, its topology, the element size at each node,
// the boundary loops boundary nodes move along, the mesh's own quality,
// and a point locator. Nothing here changes after construction.
#pragma once

#include <optional>
#include <vector>

#include "mesh/boundary.hpp"
#include "mesh/plane_frame.hpp"
#include "mesh/point_location.hpp"
#include "mesh/topology.hpp"
#include "ralign/alignment_state.hpp"
#include "ralign/mesh.hpp"
#include "ralign/options.hpp"
#include "ralign/quality.hpp"

namespace ralign {

struct ReferenceMesh {
  Mesh mesh;  // oriented consistently; a tilted plane mesh in its plane's coordinates
  // A plane mesh in a plane whose normal is not along z: that plane's frame
  // (normal the mesh's area normal, axes PlaneFrame::at's) and the mesh as
  // given. Everything else here, and every solve, works in the plane's
  // coordinates (mesh, at z = 0); positions go in and out in space.
  std::optional<PlaneFrame> frame;
  std::optional<Mesh> space;
  Topology topo;
  std::vector<double> node_size;  // #V: mean length of the edges at each node
  Boundary boundary;              // its loops (plane meshes; a surface's boundary stays fixed)
  std::vector<double> triangle_quality;  // #T: mean ratio (on a surface in 3-D, unsigned)
  QualitySummary quality;
  int inverted = 0;    // triangles inverted in the plane (0 on a surface)
  bool planar = true;  // a plane mesh: every node in z = c (any c), or in the plane of frame
  TriangleLocator locator;

  // Throws MeshError when the mesh fails check_mesh. The boundary's corners
  // are turns sharper than tuning.boundary_corner_angle.
  explicit ReferenceMesh(Mesh m, const Tuning& tuning = {});
  int num_nodes() const { return mesh.num_nodes(); }
  // The mesh, and node v's position, in space (as given).
  const Mesh& in_space() const { return space ? *space : mesh; }
  const Vec3& position(int v) const { return in_space().nodes[v]; }

 private:
  struct Placed;
  static Placed place(Mesh mesh);
  ReferenceMesh(Placed placed, const Tuning& tuning);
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
