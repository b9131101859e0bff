// Which parts of each curve are interpolated by mesh edges (section 4.3:
// two consecutive on-curve nodes in curve order must share an edge).
#pragma once

#include <vector>

#include "ralign/report.hpp"
#include "state/mesh_state.hpp"
#include "sweep/problem.hpp"

namespace ralign {

struct CurveEntry {
  int node;
  double key;  // segment + t
};

// On-curve nodes of every curve, sorted in curve order.
std::vector<std::vector<CurveEntry>> curve_orders(const Problem& p, const MeshState& s);

// Coverage, gaps and pinned points of curve c from its sorted entries.
CurveReport curve_report(const Problem& p, const MeshState& s, int c,
                         const std::vector<CurveEntry>& entries);

std::vector<CurveReport> curve_reports(const Problem& p, const MeshState& s);

bool fully_covered(const std::vector<CurveReport>& reports);
// The same verdict without measuring arc lengths (for the sweep loop).
bool fully_covered(const Problem& p, const MeshState& s);

}  // namespace ralign
