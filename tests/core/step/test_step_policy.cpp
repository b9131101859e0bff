// The time-stepping policy, with made-up solves: which it runs and which
// result it keeps.
#include <gtest/gtest.h>

#include <vector>

#include "step/step_policy.hpp"

using namespace ralign;

namespace {

Step result(AlignStatus status, double min_before, double min_after, double seconds) {
  Step a;
  a.report.status = status;
  a.report.quality_before.min = min_before;
  a.report.quality_after.min = min_after;
  a.report.seconds = seconds;
  a.report.warm_start = false;
  return a;
}

// A solve that answers `warm` from the committed state, `cold` from the
// reference and `relaxed` from the reference with epsilon relaxed (`cold`
// unless given), and records which it was asked for.
struct FakeSolves {
  FakeSolves(Step w, Step c) : warm(std::move(w)), cold(std::move(c)), relaxed(cold) {}
  FakeSolves(Step w, Step c, Step r)
      : warm(std::move(w)), cold(std::move(c)), relaxed(std::move(r)) {}
  Step warm, cold, relaxed;
  std::vector<Start> calls;
  std::vector<double> scales;
  SolveFrom fn() {
    return [this](Start s, double epsilon_scale) {
      calls.push_back(s);
      scales.push_back(epsilon_scale);
      if (s == Start::Warm) return warm;
      return epsilon_scale == 1.0 ? cold : relaxed;
    };
  }
};

}  // namespace

TEST(StepPolicy, ColdIsOneSolve) {
  FakeSolves f{result(AlignStatus::Aligned, 0.5, 0.5, 1),
               result(AlignStatus::Aligned, 0.5, 0.4, 2)};
  const Step a = solve_step(f.fn(), Start::Cold, {});
  EXPECT_EQ(f.calls, std::vector<Start>{Start::Cold});
  EXPECT_EQ(a.report.quality_after.min, 0.4);
}

TEST(StepPolicy, AGoodWarmStepIsKept) {
  FakeSolves f{result(AlignStatus::Aligned, 0.5, 0.45, 1),
               result(AlignStatus::Aligned, 0.5, 0.6, 2)};
  const Step a = solve_step(f.fn(), Start::Warm, {});
  EXPECT_EQ(f.calls, std::vector<Start>{Start::Warm});
  EXPECT_EQ(a.report.quality_after.min, 0.45);  // 0.45 >= 0.85 * 0.5: no comparison
}

TEST(StepPolicy, AWarmStepThatCannotAlignFallsBackToCold) {
  FakeSolves f{result(AlignStatus::Incomplete, 0.5, 0.45, 1),
               result(AlignStatus::Aligned, 0.7, 0.4, 2)};
  const Step a = solve_step(f.fn(), Start::Warm, {});
  EXPECT_EQ(f.calls, (std::vector<Start>{Start::Warm, Start::Cold}));
  EXPECT_EQ(a.report.status, AlignStatus::Aligned);
  EXPECT_TRUE(a.report.warm_start);
  EXPECT_TRUE(a.report.fell_back_to_cold);
  EXPECT_EQ(a.report.seconds, 3);               // both solves' time
  EXPECT_EQ(a.report.quality_before.min, 0.5);  // the state the step started from
}

TEST(StepPolicy, ADippedWarmStepKeepsTheBetterOfWarmAndCold) {
  const Tuning t;
  FakeSolves worse{result(AlignStatus::Aligned, 0.5, 0.3, 1),
                   result(AlignStatus::Aligned, 0.7, 0.25, 2)};
  Step a = solve_step(worse.fn(), Start::Warm, t);
  EXPECT_EQ(worse.calls.size(), 2u);
  EXPECT_EQ(a.report.quality_after.min, 0.3);  // cold did no better: warm kept
  EXPECT_FALSE(a.report.fell_back_to_cold);
  EXPECT_EQ(a.report.seconds, 3);

  FakeSolves better{result(AlignStatus::Aligned, 0.5, 0.3, 1),
                    result(AlignStatus::Aligned, 0.7, 0.35, 2)};
  a = solve_step(better.fn(), Start::Warm, t);
  EXPECT_EQ(a.report.quality_after.min, 0.35);
  EXPECT_TRUE(a.report.fell_back_to_cold);

  Tuning no_guard;
  no_guard.quality_guard = 0;
  FakeSolves off{result(AlignStatus::Aligned, 0.5, 0.3, 1),
                 result(AlignStatus::Aligned, 0.7, 0.35, 2)};
  solve_step(off.fn(), Start::Warm, no_guard);
  EXPECT_EQ(off.calls.size(), 1u);
}

// When neither start aligns, the step keeps the result that covers more of
// the curves: a cold solve that ran out of sweeps before it covered
// anything must not replace a warm one that missed one element.
TEST(StepPolicy, WhenBothFailTheOneThatCoversMoreIsKept) {
  auto covering = [](double fraction, double min_after) {
    Step a = result(AlignStatus::Incomplete, 0.5, min_after, 1);
    CurveReport c;
    c.length = 2;
    c.coverage = fraction;
    a.report.curves = {c};
    return a;
  };
  FakeSolves nearly{covering(0.95, 0.4), covering(0.0, 0.5)};
  Step a = solve_step(nearly.fn(), Start::Warm, {});
  EXPECT_EQ(nearly.calls.size(), 3u);  // and the relaxed cold solve, no better
  EXPECT_EQ(a.report.curves[0].coverage, 0.95);
  EXPECT_FALSE(a.report.fell_back_to_cold);
  EXPECT_FALSE(a.report.relaxed_epsilon);
  EXPECT_EQ(a.report.seconds, 3);  // every solve's time

  FakeSolves better_cold{covering(0.5, 0.4), covering(0.9, 0.5)};
  a = solve_step(better_cold.fn(), Start::Warm, {});
  EXPECT_EQ(a.report.curves[0].coverage, 0.9);
  EXPECT_TRUE(a.report.fell_back_to_cold);
}

// A step that ends incomplete gets one more cold solve with epsilon
// relaxed, kept only when it covers more.
TEST(StepPolicy, AnIncompleteStepTriesARelaxedEpsilon) {
  const Tuning t;
  auto covering = [](AlignStatus status, double fraction) {
    Step a = result(status, 0.5, 0.4, 1);
    CurveReport c;
    c.length = 1;
    c.coverage = fraction;
    a.report.curves = {c};
    return a;
  };
  // Cold: relaxed aligns, and is kept, said so.
  FakeSolves cold{covering(AlignStatus::Incomplete, 0.9), covering(AlignStatus::Incomplete, 0.9),
                  covering(AlignStatus::Aligned, 1.0)};
  Step a = solve_step(cold.fn(), Start::Cold, t);
  EXPECT_EQ(cold.calls, (std::vector<Start>{Start::Cold, Start::Cold}));
  EXPECT_EQ(cold.scales, (std::vector<double>{1.0, t.relaxed_epsilon}));
  EXPECT_EQ(a.report.status, AlignStatus::Aligned);
  EXPECT_TRUE(a.report.relaxed_epsilon);
  EXPECT_FALSE(a.report.fell_back_to_cold);
  EXPECT_EQ(a.report.seconds, 2);

  // Warm, then cold, both incomplete: relaxed aligns, a fallback.
  FakeSolves warm{covering(AlignStatus::Incomplete, 0.9), covering(AlignStatus::Incomplete, 0.8),
                  covering(AlignStatus::Aligned, 1.0)};
  a = solve_step(warm.fn(), Start::Warm, t);
  EXPECT_EQ(warm.calls.size(), 3u);
  EXPECT_EQ(a.report.status, AlignStatus::Aligned);
  EXPECT_TRUE(a.report.relaxed_epsilon);
  EXPECT_TRUE(a.report.fell_back_to_cold);
  EXPECT_EQ(a.report.quality_before.min, 0.5);
  EXPECT_EQ(a.report.seconds, 3);

  // A relaxed result with a sliver is not kept.
  Step sliver = covering(AlignStatus::Aligned, 1.0);
  sliver.report.warnings.push_back({});
  FakeSolves thin{covering(AlignStatus::Incomplete, 0.9), covering(AlignStatus::Incomplete, 0.9),
                  sliver};
  a = solve_step(thin.fn(), Start::Cold, t);
  EXPECT_EQ(thin.calls.size(), 2u);
  EXPECT_EQ(a.report.status, AlignStatus::Incomplete);
  EXPECT_FALSE(a.report.relaxed_epsilon);

  // An aligned step never tries it; a rejected one neither; 1 turns it off.
  FakeSolves fine{covering(AlignStatus::Aligned, 1.0), covering(AlignStatus::Aligned, 1.0)};
  solve_step(fine.fn(), Start::Cold, t);
  EXPECT_EQ(fine.calls.size(), 1u);
  FakeSolves refused{result(AlignStatus::Rejected, 0, 0, 1),
                     result(AlignStatus::Rejected, 0, 0, 1)};
  solve_step(refused.fn(), Start::Cold, t);
  EXPECT_EQ(refused.calls.size(), 1u);
  Tuning off;
  off.relaxed_epsilon = 1;
  FakeSolves no{covering(AlignStatus::Incomplete, 0.9), covering(AlignStatus::Incomplete, 0.9),
                covering(AlignStatus::Aligned, 1.0)};
  a = solve_step(no.fn(), Start::Cold, off);
  EXPECT_EQ(no.calls.size(), 1u);
  EXPECT_EQ(a.report.status, AlignStatus::Incomplete);
}

namespace {

// A result that covers every curve, at min quality `min_after`: aligned, or
// incomplete because it is below AlignOptions::min_quality (its warnings
// are of triangles below the floor, not slivers).
Step covering_all(AlignStatus status, double min_after) {
  Step a = result(status, 0.8, min_after, 1);
  CurveReport c;
  c.id = "c";
  c.length = 1;
  c.coverage = 1;
  a.report.curves = {c};
  if (status == AlignStatus::Incomplete) {
    QualityWarning w;
    w.quality = min_after;
    w.sliver = false;
    a.report.warnings = {w};
  }
  return a;
}

// Warm, cold and relaxed solves that cover every curve below the floor.
FakeSolves below_floor(double warm, double cold, double relaxed) {
  return {covering_all(AlignStatus::Incomplete, warm), covering_all(AlignStatus::Incomplete, cold),
          covering_all(AlignStatus::Incomplete, relaxed)};
}

Step uncovered(double min_after) {
  Step a = result(AlignStatus::Incomplete, 0.8, min_after, 1);
  CurveReport c;
  c.id = "c";
  c.length = 1;
  c.coverage = 0.9;
  c.gaps.push_back({});
  a.report.curves = {c};
  return a;
}

}  // namespace

// Issue 27, finding 7: a step below the quality floor is not a curve left
// uncovered. The relaxed solve that reaches the floor says why it ran; when
// every attempt misses the floor, the best mesh is the step's.
TEST(StepPolicy, AQualityFloorIsNamedAndTheBestMeshIsKept) {
  const Tuning t;
  // Below the floor with the given epsilon, at it with the relaxed one.
  FakeSolves floor{covering_all(AlignStatus::Incomplete, 0.23),
                   covering_all(AlignStatus::Incomplete, 0.23),
                   covering_all(AlignStatus::Aligned, 0.27)};
  Step a = solve_step(floor.fn(), Start::Cold, t);
  EXPECT_EQ(a.report.status, AlignStatus::Aligned);
  EXPECT_TRUE(a.report.relaxed_epsilon);
  EXPECT_NE(a.report.relaxed_reason.find("quality floor"), std::string::npos)
      << a.report.relaxed_reason;
  EXPECT_EQ(a.report.relaxed_reason.find("uncovered"), std::string::npos)
      << a.report.relaxed_reason;

  // A curve left uncovered, then covered but below the floor: the covering
  // one is kept (its warnings are of the floor, not slivers), said so.
  FakeSolves gap{uncovered(0.201), uncovered(0.201), covering_all(AlignStatus::Incomplete, 0.310)};
  a = solve_step(gap.fn(), Start::Cold, t);
  EXPECT_EQ(a.report.quality_after.min, 0.310);
  EXPECT_TRUE(a.report.relaxed_epsilon);
  EXPECT_NE(a.report.relaxed_reason.find("'c' uncovered"), std::string::npos)
      << a.report.relaxed_reason;

  // Both below the floor: the higher minimum is kept, whichever solve it came from.
  FakeSolves worse = below_floor(0.31, 0.31, 0.20);
  a = solve_step(worse.fn(), Start::Cold, t);
  EXPECT_EQ(a.report.quality_after.min, 0.31);
  EXPECT_FALSE(a.report.relaxed_epsilon);
  FakeSolves warm = below_floor(0.28, 0.31, 0.20);
  a = solve_step(warm.fn(), Start::Warm, t);
  EXPECT_EQ(a.report.quality_after.min, 0.31);
  EXPECT_TRUE(a.report.fell_back_to_cold);
}
