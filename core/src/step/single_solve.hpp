// One projecting/smoothing solve from a given state: the mechanism of a
// step (set up the run, carry the nodes for a warm start, run, report),
// without the choice between warm and cold, which is step_policy.hpp's.
//
// A solve runs on an image of its start (the start loaded for the
// geometry) and gives the image back as it found it: what it returns is
// the change it makes to the start. On a large mesh a warm step then costs
// what it moves, not copies of the mesh.
#pragma once

#include <vector>

#include "geometry/geometry.hpp"
#include "ralign/aligner.hpp"
#include "ralign/alignment_state.hpp"
#include "ralign/options.hpp"
#include "ralign/spline.hpp"
#include "ralign/stop_check.hpp"
#include "state/mesh_state.hpp"
#include "state/reference_mesh.hpp"

namespace ralign {

// A state loaded for a geometry: the MeshState a run moves (positions in
// the geometry's chart, roles, places, no touches) and the triangle
// qualities the run updates where it moves nodes.
struct StartImage {
  MeshState mesh;
  std::vector<double> quality;
};

StartImage load_image(const Geometry& geometry, const AlignmentState& start);
// `image` of the state before `applied` was applied to `state`, brought to
// `state` (after it) at the nodes and triangles the change holds.
void update_image(const Geometry& geometry, const AlignmentState& state, const StateChange& applied,
                  StartImage& image);

// Cold: every node active. Warm: the on-curve nodes of `start` carried to
// the moved curves, only what changed active. `image` is load_image of
// `start` for `geometry` and is given back so. The curves have passed
// geometry.check_curves. The result is never tangled when the start was
// not; its status says whether every curve is covered. Throws Cancelled
// when `stop` says so before a sweep (the image given back too).
Step solve_in_place(const ReferenceMesh& ref, const AlignOptions& options, const Geometry& geometry,
                    std::vector<Curve> curves, const AlignmentState& start, StartImage& image,
                    bool warm, const StopCheck& stop = {});

}  // namespace ralign
