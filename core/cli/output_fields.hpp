// The fields written with an aligned mesh (VTU/VTK point and cell data):
//   point  on_curve        index of the curve the node sits on, -1 if none
//          role            NodeRole as a number (0 Free, 1 Fixed, 2 OnBoundary,
//                          3 OnCurve, 4 Pinned, 5 Forced, 6 OnWall)
//          displacement_x  position minus reference position
//          displacement_y
//          displacement_z
//   cell   quality         signed mean ratio of each triangle, as the
//                          alignment measures it: in the mesh's plane, or on
//                          a surface in the triangle's own plane, negative
//                          when turned against the reference surface
#pragma once

#include "ralign/alignment_state.hpp"
#include "ralign/io/mesh_io.hpp"
#include "ralign/mesh.hpp"

namespace ralign::cli {

// reference: the input mesh; state: an alignment of it (same node count).
io::MeshFields output_fields(const Mesh& reference, const AlignmentState& state);

// The reference topology at the state's positions.
Mesh mesh_at(const Mesh& reference, const AlignmentState& state);

// Curve index of each node (-1 when the node is on no curve).
std::vector<int> on_curve_index(const AlignmentState& state);

}  // namespace ralign::cli
