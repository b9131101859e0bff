#include "text_summary.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace ralign::cli {
namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

std::string quality_line(const QualitySummary& q) {
  return "min " + fixed(q.min, 3) + "  mean " + fixed(q.mean, 3) + "  max " + fixed(q.max, 3) +
         "  inverted " + std::to_string(q.inverted);
}

std::string histogram_chart(const QualitySummary& q, int bar_width) {
  const int top = std::max(1, *std::max_element(q.histogram.begin(), q.histogram.end()));
  std::ostringstream s;
  for (int b = 0; b < 10; ++b) {
    const int n = q.histogram[b];
    const int len = n == 0 ? 0 : std::max(1, n * bar_width / top);
    s << "  [" << fixed(b / 10.0, 1) << ", " << fixed((b + 1) / 10.0, 1) << (b == 9 ? "]" : ")")
      << "  " << std::string(len, '#') << std::string(bar_width - len, ' ') << "  " << n << '\n';
  }
  if (q.inverted > 0) s << "  inverted    " << q.inverted << '\n';
  return s.str();
}

std::string align_summary(const AlignReport& r) {
  std::ostringstream s;
  s << "status: " << to_string(r.status) << '\n';
  if (!r.message.empty()) s << "  " << r.message << '\n';
  for (const CurveReport& c : r.curves) {
    s << "curve '" << c.id << "': coverage " << fixed(c.coverage, 4) << ", " << c.nodes_on_curve
      << " nodes on it, pinned " << c.pinned_met << "/" << c.pinned_total << ", " << c.gaps.size()
      << " gaps, length " << fixed(c.length, 4) << '\n';
  }
  s << "quality: min " << fixed(r.quality_before.min, 3) << " -> " << fixed(r.quality_after.min, 3)
    << ", mean " << fixed(r.quality_before.mean, 3) << " -> " << fixed(r.quality_after.mean, 3)
    << ", inverted " << r.quality_before.inverted << " -> " << r.quality_after.inverted << '\n';
  s << "iterations: " << r.iterations << " (curves covered after " << r.iterations_to_cover
    << "), forced projections " << r.forced_projections << ", nodes moved " << r.nodes_moved
    << '\n';
  if (r.relaxed_epsilon) s << "epsilon relaxed: " << r.relaxed_reason << '\n';
  for (const CurveSnap& c : r.snaps)
    s << "curve '" << c.curve << "' point " << c.point << " moved onto " << c.onto << " by "
      << c.distance << ", to (" << c.to.x() << ", " << c.to.y() << ")\n";
  for (const QualityWarning& w : r.warnings)
    s << "warning: triangle " << w.triangle << " has quality " << fixed(w.quality, 3) << " at ("
      << w.where.x() << ", " << w.where.y() << ", " << w.where.z() << ")"
      << (w.why.empty() ? "" : ", " + w.why) << '\n';
  s << "time: " << fixed(r.seconds * 1e3, 1) << " ms\n";
  return s.str();
}

}  // namespace ralign::cli
