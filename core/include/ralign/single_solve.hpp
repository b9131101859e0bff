// One projecting/smoothing solve from a given state: the mechanism of a
// step (set up the run, carry the nodes for a warm start, run, report),
// without the choice between warm and cold, which is step_policy.hpp's.
#pragma once

#include <vector>

#include "ralign/alignment_state.hpp"
#include "ralign/geometry.hpp"
#include "ralign/options.hpp"
#include "ralign/reference_mesh.hpp"
#include "ralign/report.hpp"
#include "ralign/spline.hpp"
#include "ralign/stop_check.hpp"

namespace ralign {

struct Alignment {
  AlignReport report;
  AlignmentState state;
};

// Cold: every node active, from `start` (the reference state). Warm: the
// on-curve nodes of `start` carried to the moved curves, only what changed
// active. The curves have passed geometry.check_curves. The state returned
// is never tangled when the start was not; its status says whether every
// curve is covered. Throws Cancelled when `stop` says so before a sweep.
Alignment solve_from(const ReferenceMesh& ref, const AlignOptions& options,
                     const Geometry& geometry, std::vector<Curve> curves,
                     const AlignmentState& start, bool warm, const StopCheck& stop = {});

}  // namespace ralign
