// One projecting/smoothing solve from a given state: the mechanism of a
// step (set up the run, carry the nodes for a warm start, run, report),
// without the choice between warm and cold, which is step_policy.hpp's.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "ralign/alignment_state.hpp"
#include "ralign/geometry.hpp"
#include "ralign/mesh_state.hpp"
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

// A warm solve_from run in place, for a step on a large mesh that moves a
// small part of it: `work` is `state` loaded (Geometry::load, no touches),
// and only what the step changes is written. When `keep` accepts the
// report, `state` becomes the result (as solve_from would give it, bit for
// bit) and `work` stays its loaded image. Otherwise both are put back as
// they were and `result` is solve_from's Alignment, for the step policy to
// weigh. On Cancelled both are put back too.
using KeepTest = std::function<bool(const AlignReport&)>;
struct InPlaceResult {
  AlignReport report;
  bool kept = false;
  std::optional<Alignment> result;  // when not kept
};
InPlaceResult advance_in_place(const ReferenceMesh& ref, const AlignOptions& options,
                               const Geometry& geometry, std::vector<Curve> curves,
                               AlignmentState& state, MeshState& work, const KeepTest& keep,
                               const StopCheck& stop = {});

}  // namespace ralign
