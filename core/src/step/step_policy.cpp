#include "step/step_policy.hpp"

#include <cstdio>
#include <string>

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

bool covered(const CurveReport& c) {
  return c.coverage >= 1 && c.gaps.empty() && c.pinned_met == c.pinned_total;
}

// How far a result got, worst first: rejected; a curve left uncovered;
// every curve covered but the minimum quality below AlignOptions::
// min_quality (the only other way to end incomplete); aligned.
enum class Reach { Rejected, Uncovered, BelowFloor, Aligned };

Reach reach(const AlignReport& r) {
  if (r.status == AlignStatus::Aligned) return Reach::Aligned;
  if (r.status == AlignStatus::Rejected) return Reach::Rejected;
  for (const CurveReport& c : r.curves)
    if (!covered(c)) return Reach::Uncovered;
  return Reach::BelowFloor;
}

// Whether r is better than base: it gets further, or as far with more of
// the curves covered, or (both below the floor) with a higher minimum.
// Without a floor this is "aligns, or covers more".
bool better(const AlignReport& r, const AlignReport& base) {
  const Reach a = reach(r), b = reach(base);
  if (a != b) return a > b;
  if (a == Reach::Uncovered) return covered_length(r) > covered_length(base);
  if (a == Reach::BelowFloor) return r.quality_after.min > base.quality_after.min;
  return false;
}

// A warning of a sliver (Tuning::sliver_fraction), not only of a triangle
// below the floor.
bool has_sliver(const AlignReport& r) {
  for (const QualityWarning& w : r.warnings)
    if (w.sliver) return true;
  return false;
}

// Why the given epsilon was not enough (the relaxed solve's reason).
std::string relaxed_reason(const AlignReport& given) {
  if (reach(given) == Reach::BelowFloor) {
    char q[32];
    std::snprintf(q, sizeof q, "%.3f", given.quality_after.min);
    return std::string("the given epsilon ended below the quality floor (minimum quality ") + q +
           "), a looser one did better";
  }
  std::string ids;
  for (const CurveReport& c : given.curves)
    if (!covered(c)) ids += (ids.empty() ? "'" : ", '") + c.id + "'";
  return "the given epsilon left curve " + ids + " uncovered, a looser one covered more";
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
  // Neither aligns: the better of the two (a cold solve can run out of
  // sweeps before it covers anything, where the warm one missed an element).
  const bool cold_worse = r.status == AlignStatus::Incomplete && !better(cold.report, r);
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
  // Kept when it does better and leaves no sliver; when every attempt misses
  // the floor, the one with the highest minimum quality is the step's.
  if (!better(relaxed.report, best.report) || has_sliver(relaxed.report))
    return plus_time(std::move(best), relaxed);
  relaxed.report.relaxed_epsilon = true;
  relaxed.report.relaxed_reason = relaxed_reason(best.report);
  return start == Start::Warm ? as_fallback(std::move(relaxed), best)
                              : plus_time(std::move(relaxed), best);
}

}  // namespace ralign
