// The projecting/smoothing iteration (sections 2-4): pin the points that
// must be nodes, sweep until every curve is interpolated by mesh edges and
// nothing moves, repair gaps on the way. The workspace never ends tangled:
// if the last sweep leaves inverted triangles (or loses a coverage it had),
// the first covered valid state, or else the starting one, is restored.
#pragma once

#include "ralign/workspace.hpp"

namespace ralign {

struct RunStats {
  int iterations = 0;            // sweeps done
  int iterations_to_cover = -1;  // sweeps until every curve was first covered
  int forced = 0;                // forced projections
  bool restored = false;         // a valid earlier state had to be restored
  bool covered = false;
  int inverted = 0;
};

// Throws Cancelled when ws.stop says so before a sweep.
RunStats run_projecting_smoothing(Workspace& ws);

}  // namespace ralign
