// Which parts of each curve are interpolated by mesh edges (section 4.3:
// two consecutive on-curve nodes in curve order must share an edge).
#pragma once

#include <vector>

#include "ralign/report.hpp"
#include "ralign/workspace.hpp"

namespace ralign {

struct CurveEntry {
  int node;
  double key;  // segment + t
};

// On-curve nodes of every curve, sorted in curve order.
std::vector<std::vector<CurveEntry>> curve_orders(const Workspace& ws);

// Coverage, gaps and pinned points of curve c from its sorted entries.
CurveReport curve_report(const Workspace& ws, int c, const std::vector<CurveEntry>& entries);

std::vector<CurveReport> curve_reports(const Workspace& ws);

bool fully_covered(const std::vector<CurveReport>& reports);
// The same verdict without measuring arc lengths (for the sweep loop).
bool fully_covered(const Workspace& ws);

}  // namespace ralign
