#include "ralign/step_policy.hpp"

namespace ralign {
namespace {

// The cold result of a warm step: reported as a warm step that fell back,
// its quality "before" that of the state the step started from.
Alignment as_fallback(Alignment cold, const Alignment& warm) {
  cold.report.warm_start = true;
  cold.report.fell_back_to_cold = true;
  cold.report.seconds += warm.report.seconds;
  cold.report.quality_before = warm.report.quality_before;
  return cold;
}

// Arc length of the curves interpolated by mesh edges.
double covered_length(const AlignReport& r) {
  double sum = 0;
  for (const CurveReport& c : r.curves) sum += c.coverage * c.length;
  return sum;
}

// Warm first, cold when it fails or (guard) dips; epsilon as given.
Alignment warm_or_cold(const SolveFrom& solve, Start start, const Tuning& tuning, bool guard) {
  Alignment warm = solve(start, 1.0);
  if (start == Start::Cold) return warm;
  const AlignReport& r = warm.report;
  const bool failed = r.status != AlignStatus::Aligned;
  const bool dipped =
      guard && !failed && r.quality_after.min < tuning.quality_guard * r.quality_before.min;
  if (!failed && !dipped) return warm;
  Alignment cold = solve(Start::Cold, 1.0);
  const bool cold_better = cold.report.status == AlignStatus::Aligned &&
                           cold.report.quality_after.min > r.quality_after.min;
  // Neither aligns: the one that covers more (a cold solve can run out of
  // sweeps before it covers anything, where the warm one missed an element).
  const bool cold_worse = r.status == AlignStatus::Incomplete &&
                          cold.report.status != AlignStatus::Aligned &&
                          covered_length(cold.report) <= covered_length(r);
  if ((dipped && !cold_better) || (failed && cold_worse)) {
    warm.report.seconds += cold.report.seconds;
    return warm;
  }
  return as_fallback(std::move(cold), warm);
}

}  // namespace

Alignment solve_step(const SolveFrom& solve, Start start, const Tuning& tuning, bool guard) {
  Alignment best = warm_or_cold(solve, start, tuning, guard);
  if (best.report.status != AlignStatus::Incomplete || tuning.relaxed_epsilon >= 1) return best;
  Alignment relaxed = solve(Start::Cold, tuning.relaxed_epsilon);
  // Kept when it covers more and leaves no sliver (no quality warning).
  const bool covers_more = relaxed.report.status == AlignStatus::Aligned ||
                           (relaxed.report.status == AlignStatus::Incomplete &&
                            covered_length(relaxed.report) > covered_length(best.report));
  if (!covers_more || !relaxed.report.warnings.empty()) {
    best.report.seconds += relaxed.report.seconds;
    return best;
  }
  relaxed.report.relaxed_epsilon = true;
  if (start == Start::Warm)
    relaxed = as_fallback(std::move(relaxed), best);
  else
    relaxed.report.seconds += best.report.seconds;
  return relaxed;
}

}  // namespace ralign
