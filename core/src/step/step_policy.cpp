#include "step/step_policy.hpp"

namespace ralign {
namespace {

// A result kept, with the time of another solve the step ran.
Step plus_time(Step kept, const Step& other) {
  kept.report.seconds += other.report.seconds;
  return kept;
}

// The cold result of a warm step: reported as a warm step that fell back,
// its quality "before" that of the state the step started from.
Step as_fallback(Step cold, const Step& warm) {
  cold.report.warm_start = true;
  cold.report.fell_back_to_cold = true;
  cold.report.quality_before = warm.report.quality_before;
  return plus_time(std::move(cold), warm);
}

// Arc length of the curves interpolated by mesh edges.
double covered_length(const AlignReport& r) {
  double sum = 0;
  for (const CurveReport& c : r.curves) sum += c.coverage * c.length;
  return sum;
}

// Whether r covers more of the curves than base: an aligned result does; an
// incomplete one when it covers more arc length; a rejected one never.
bool covers_more(const AlignReport& r, const AlignReport& base) {
  return r.status == AlignStatus::Aligned ||
         (r.status == AlignStatus::Incomplete && covered_length(r) > covered_length(base));
}

// Whether an aligned warm result dipped below the guard.
bool dipped(const AlignReport& r, const Tuning& tuning, bool guard) {
  return guard && r.status == AlignStatus::Aligned &&
         r.quality_after.min < tuning.quality_guard * r.quality_before.min;
}

// Warm first, cold when it fails or (guard) dips; epsilon as given.
Step warm_or_cold(const SolveFrom& solve, Start start, const Tuning& tuning, bool guard) {
  Step warm = solve(start, 1.0);
  if (start == Start::Cold) return warm;
  if (warm_is_final(warm.report, tuning, guard)) return warm;
  const AlignReport& r = warm.report;
  const bool failed = r.status != AlignStatus::Aligned;
  const bool dip = dipped(r, tuning, guard);
  Step cold = solve(Start::Cold, 1.0);
  const bool cold_better = cold.report.status == AlignStatus::Aligned &&
                           cold.report.quality_after.min > r.quality_after.min;
  // Neither aligns: the one that covers more (a cold solve can run out of
  // sweeps before it covers anything, where the warm one missed an element).
  const bool cold_worse = r.status == AlignStatus::Incomplete && !covers_more(cold.report, r);
  if ((dip && !cold_better) || (failed && cold_worse)) return plus_time(std::move(warm), cold);
  return as_fallback(std::move(cold), warm);
}

}  // namespace

bool warm_is_final(const AlignReport& warm, const Tuning& tuning, bool guard) {
  return warm.status == AlignStatus::Aligned && !dipped(warm, tuning, guard);
}

Step solve_step(const SolveFrom& solve, Start start, const Tuning& tuning, bool guard) {
  Step best = warm_or_cold(solve, start, tuning, guard);
  if (best.report.status != AlignStatus::Incomplete || tuning.relaxed_epsilon >= 1) return best;
  Step relaxed = solve(Start::Cold, tuning.relaxed_epsilon);
  // Kept when it covers more and leaves no sliver (no quality warning).
  if (!covers_more(relaxed.report, best.report) || !relaxed.report.warnings.empty())
    return plus_time(std::move(best), relaxed);
  relaxed.report.relaxed_epsilon = true;
  return start == Start::Warm ? as_fallback(std::move(relaxed), best)
                              : plus_time(std::move(relaxed), best);
}

}  // namespace ralign
