// The projecting/smoothing iteration (sections 2-4): pin the points that
// must be nodes, sweep until every curve is interpolated by mesh edges and
// nothing moves, repair gaps on the way. The state never ends tangled: if
// the last sweep leaves inverted triangles (or loses a coverage it had),
// the first covered valid state, or else the starting one, is restored.
// When it stops is said in tuning.hpp.
#pragma once

#include "ralign/report.hpp"
#include "state/mesh_state.hpp"
#include "state/schedule.hpp"
#include "sweep/problem.hpp"

namespace ralign {

struct RunStats {
  int iterations = 0;            // sweeps done
  int iterations_to_cover = -1;  // sweeps until every curve was first covered
  int forced = 0;                // forced projections
  int extracted = 0;             // extractions, over all sweeps
  bool restored = false;         // a valid earlier state had to be restored
  bool covered = false;
  int inverted = 0;
  GlobalPhase global;  // the global phase's, when one ran after it or instead of it
};

// Throws Cancelled when p.stop says so before a sweep.
RunStats run_projecting_smoothing(const Problem& p, MeshState& s, Schedule& sched);

}  // namespace ralign
