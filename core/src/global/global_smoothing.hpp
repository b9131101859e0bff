// The global phase (AlignOptions::smoothing = Global): once projecting/
// smoothing has aligned the curves, the objective of the whole mesh (or of
// the band Tuning::Global::reach) is minimised to convergence with every
// movable node at once — free nodes in the plane, on-curve nodes along
// their curves, boundary nodes along their boundary loops; pinned, forced,
// fixed and corner nodes stay (global_objective.hpp). No step that inverts
// a triangle is ever taken, so coverage and validity are kept: the curve
// nodes keep their curves and their order along them.
#pragma once

#include "global/global_objective.hpp"
#include "ralign/report.hpp"
#include "state/mesh_state.hpp"
#include "sweep/problem.hpp"

namespace ralign {

// Plane meshes; a surface is left as it is (NotRun), and so is a tangled
// state that cannot be untangled (Tangled).
// `pulls`: free nodes drawn towards the curves (global_objective.hpp).
// The band is Tuning::Global::reach, or `reach` rings of a curve node.
GlobalPhase smooth_globally(const Problem& p, MeshState& s,
                            const std::vector<Attraction>& pulls = {});
GlobalPhase smooth_globally(const Problem& p, MeshState& s, int reach,
                            const std::vector<Attraction>& pulls);

}  // namespace ralign
