// The global phase (AlignOptions::smoothing = Global): once projecting/
// smoothing has aligned the curves, the objective of the whole mesh (or of
// the band Tuning::Global::reach) is minimised to convergence with every
// movable node at once — free nodes in the plane, on-curve nodes along
// their curves, boundary nodes along their boundary loops; pinned, forced,
// fixed and corner nodes stay (global_objective.hpp). No step that inverts
// a triangle is ever taken, so coverage and validity are kept: the curve
// nodes keep their curves and their order along them.
#pragma once

#include "ralign/global_objective.hpp"
#include "ralign/mesh_state.hpp"
#include "ralign/problem.hpp"

namespace ralign {

struct GlobalStats {
  int dofs = 0;               // degrees of freedom
  int iterations = 0;         // Newton steps taken
  int cg_iterations = 0;      // over every step (0 with Cholesky)
  bool coarse_level = false;  // CG's coarse level was built (coarse_space.hpp)
  double energy_before = 0, energy_after = 0;
  bool converged = false;  // the last step moved no node more than the tolerance
};

// Plane meshes whose state is valid; a surface, or a tangled state, is left
// as it is (dofs = 0).
// `pulls`: free nodes drawn towards the curves (global_objective.hpp).
// The band is Tuning::Global::reach, or `reach` rings of a curve node.
GlobalStats smooth_globally(const Problem& p, MeshState& s,
                            const std::vector<Attraction>& pulls = {});
GlobalStats smooth_globally(const Problem& p, MeshState& s, int reach,
                            const std::vector<Attraction>& pulls);

}  // namespace ralign
