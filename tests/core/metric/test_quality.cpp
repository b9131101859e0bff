#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "ralign/demo_cases.hpp"
#include "ralign/quality.hpp"

using namespace ralign;

TEST(Quality, EquilateralIsOne) {
  const Vec2 a(0, 0), b(1, 0), c(0.5, std::sqrt(3.0) / 2);
  EXPECT_NEAR(mean_ratio(a, b, c), 1.0, 1e-14);
  EXPECT_NEAR(condition_number_quality(a, b, c), 1.0, 1e-14);
}

TEST(Quality, RightIsoscelesIsSqrt3Over2) {
  EXPECT_NEAR(mean_ratio(Vec2(0, 0), Vec2(1, 0), Vec2(1, 1)), std::sqrt(3.0) / 2, 1e-14);
}

TEST(Quality, InvertedIsNegativeDegenerateIsZero) {
  EXPECT_LT(mean_ratio(Vec2(0, 0), Vec2(0, 1), Vec2(1, 0)), 0.0);
  EXPECT_EQ(mean_ratio(Vec2(0, 0), Vec2(1, 0), Vec2(2, 0)), 0.0);
  EXPECT_LT(condition_number_quality(Vec2(0, 0), Vec2(0, 1), Vec2(1, 0)), 0.0);
}

TEST(Quality, ConditionNumberEqualsMeanRatioInThePlane) {
  const Vec2 a(0.1, -0.3), b(1.7, 0.2), c(0.4, 0.9);
  EXPECT_NEAR(condition_number_quality(a, b, c), mean_ratio(a, b, c), 1e-13);
}

TEST(Quality, SpaceTriangleMeasuredInItsPlane) {
  const Vec3 a(0, 0, 0), b(1, 0, 1), c(0, 1, 0);
  const double l1 = 2, l2 = 1, l3 = 3;  // squared lengths
  const double area = 0.5 * Vec3(1, 0, 1).cross(Vec3(0, 1, 0)).norm();
  EXPECT_NEAR(mean_ratio(a, b, c), 4 * std::sqrt(3.0) * area / (l1 + l2 + l3), 1e-14);
}

TEST(Quality, SummaryOfTheNacaGrid) {
  const QualitySummary s = summarize_quality(naca0012_grid());
  EXPECT_EQ(s.count, 8364);
  EXPECT_EQ(s.inverted, 0);
  EXPECT_NEAR(s.min, 0.866, 1e-3);
  EXPECT_NEAR(s.mean, 0.866, 1e-3);
  EXPECT_EQ(s.histogram[8], 8364);
}

TEST(Quality, HistogramCountsInvertedApart) {
  const QualitySummary s = summarize_quality(std::vector<double>{-0.2, 0.05, 0.55, 1.0});
  EXPECT_EQ(s.inverted, 1);
  EXPECT_EQ(s.histogram[0], 1);
  EXPECT_EQ(s.histogram[5], 1);
  EXPECT_EQ(s.histogram[9], 1);
  EXPECT_DOUBLE_EQ(s.min, -0.2);
}

// Found under UndefinedBehaviorSanitizer (issue 13): a NaN quality, from a
// surface mesh at z = 1e300, was converted to a histogram index.
TEST(Quality, NonFiniteValuesAreCountedButNeverBinned) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const QualitySummary s = summarize_quality({0.5, nan, inf, -inf, 1.0, 0.95, 1e300});
  EXPECT_EQ(s.count, 7);
  EXPECT_EQ(s.inverted, 3);  // NaN, +inf, -inf
  EXPECT_EQ(s.histogram[5], 1);
  EXPECT_EQ(s.histogram[9], 3);  // 1.0, 0.95 and 1e300 (above 1: the last bin)
  int binned = 0;
  for (int c : s.histogram) binned += c;
  EXPECT_EQ(binned + s.inverted, s.count);
  EXPECT_TRUE(std::isnan(s.min) && std::isnan(s.max) && std::isnan(s.mean));

  const QualitySummary no_nan = summarize_quality({0.5, inf});
  EXPECT_EQ(no_nan.inverted, 1);
  EXPECT_EQ(no_nan.min, 0.5);
}

// A warm step updates the summary from the triangles it changed: the
// figures must be those of summarizing every triangle again, including
// when the changed triangle held the minimum or becomes inverted.
TEST(Quality, SummaryFromChangesEqualsTheFullSummary) {
  std::vector<double> q;
  for (int i = 0; i < 1001; ++i) q.push_back(0.3 + 0.6 * std::fmod(0.618034 * i, 1.0));
  q[17] = 0.05;  // the minimum
  const QualitySummary before = summarize_quality(q);
  const std::vector<std::pair<int, double>> edits = {{17, 0.8}, {400, -0.1}, {999, 1.0}, {3, 0.45}};
  std::vector<std::pair<double, double>> changes;
  for (const auto& [f, to] : edits) {
    changes.push_back({q[f], to});
    q[f] = to;
  }
  const QualitySummary full = summarize_quality(q), changed = summarize_quality(q, before, changes);
  EXPECT_EQ(changed.count, full.count);
  EXPECT_EQ(changed.inverted, 1);
  EXPECT_EQ(changed.inverted, full.inverted);
  EXPECT_EQ(changed.histogram, full.histogram);
  EXPECT_EQ(changed.min, -0.1);
  EXPECT_EQ(changed.min, full.min);
  EXPECT_EQ(changed.max, full.max);
  EXPECT_EQ(changed.mean, full.mean);
}
