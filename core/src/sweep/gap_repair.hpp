// Detection and reconstruction of discontinuities of the interpolated curve
// (section 4.3). A gap is a pair of consecutive on-curve nodes not joined by
// an edge. Repair escalates: first epsilon is relaxed around the gap; when
// the gap persists, the nodes on the shortest mesh path across it are forced
// onto the curve and held there while their neighbours untangle.
#pragma once

#include <map>
#include <utility>
#include <vector>

#include "ralign/report.hpp"
#include "state/mesh_state.hpp"
#include "state/schedule.hpp"
#include "sweep/problem.hpp"

namespace ralign {

struct GapRepair {
  // How many sweeps each gap (by its end nodes) has persisted.
  std::map<std::pair<int, int>, int> age;
  int forced = 0;  // forced projections so far (extraction is the sweep's: SweepStats)
};

// Acts on every gap of the reports. Returns the number of actions taken.
int repair_gaps(const Problem& p, MeshState& s, Schedule& sched,
                const std::vector<CurveReport>& reports, GapRepair& state);

}  // namespace ralign
