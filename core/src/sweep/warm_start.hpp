// Warm start (the service's incremental step): carries the on-curve nodes of
// the previous alignment to their parameters on the moved curves, spreads
// their displacement over a band of free nodes so the motion does not
// tangle the mesh, and activates only that band for projecting/smoothing.
#pragma once

#include "state/mesh_state.hpp"
#include "state/schedule.hpp"
#include "sweep/problem.hpp"

namespace ralign {

// s holds the starting state's positions, roles and places (curve indices
// of p.start.curves); p.curves are the moved curves. Curves are matched by
// id; nodes of a removed curve become free; a curve whose number of points
// changed is matched by arc-length fraction. Returns the nodes moved.
int carry_to_moved_curves(const Problem& p, MeshState& s, Schedule& sched);

}  // namespace ralign
