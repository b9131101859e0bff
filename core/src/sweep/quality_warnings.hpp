// No silent slivers: the triangles an alignment leaves far below the mesh's
// own quality, each with where it is and what it sits next to (a curve's
// end on the boundary, a meeting of curves, a corner, a forced node).
#pragma once

#include <vector>

#include "ralign/report.hpp"
#include "state/mesh_state.hpp"
#include "sweep/problem.hpp"

namespace ralign {

// Triangles whose quality q[f] is below the threshold: the larger of
// Tuning::sliver_fraction times the reference minimum and the floor
// (AlignOptions::min_quality), the worst first, at most Tuning::max_warnings.
// `min` is the minimum of q (no scan when it is above the threshold).
std::vector<QualityWarning> quality_warnings(const Problem& p, const MeshState& s,
                                             const std::vector<double>& q, double min,
                                             double floor);

}  // namespace ralign
