// Short human-readable summaries printed by the commands (stdout).
#pragma once

#include <string>

#include "ralign/quality.hpp"
#include "ralign/report.hpp"

namespace ralign::cli {

// "min 0.357  mean 0.875  max 0.999  inverted 0"
std::string quality_line(const QualitySummary& q);
// Ten lines "  [0.8, 0.9)  ######        1234", bars scaled to the largest bin.
std::string histogram_chart(const QualitySummary& q, int bar_width = 40);
// Status, per-curve coverage, quality before -> after, iterations, time.
std::string align_summary(const AlignReport& r);

}  // namespace ralign::cli
