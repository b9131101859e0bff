// No silent slivers: an aligned result far below the mesh's own quality
// says so, and a quality floor turns it into an incomplete one.
#include <gtest/gtest.h>

#include "hand_run.hpp"
#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"

using namespace ralign;
using namespace ralign::test;

namespace {

// Two prescribed points a twentieth of an element apart: the edge between
// their nodes is that short, and its triangles slivers.
CurveSpec close_pair() {
  CurveSpec c = open_curve("pair", {{0.3, 0.3}, {0.5, 0.52}, {0.5025, 0.52}, {0.7, 0.7}});
  c.prescribed = {1, 2};
  return c;
}

}  // namespace

TEST(QualityWarnings, ASliverIsNamedWithWhereAndWhy) {
  Aligner al(triangulated_grid(20, 20, 0, 1, 0, 1));
  const AlignReport r = al.align({close_pair()});
  ASSERT_EQ(r.status, AlignStatus::Aligned) << r.message;
  ASSERT_FALSE(r.warnings.empty());
  const QualityWarning& w = r.warnings.front();
  EXPECT_EQ(w.quality, r.quality_after.min);  // the worst first
  EXPECT_LT(w.quality, 0.25 * 0.866);
  EXPECT_LT((w.where - Vec3(0.501, 0.52, 0)).norm(), 0.05);
  EXPECT_TRUE(w.sliver);
  EXPECT_NE(w.why.find("curve 'pair''s prescribed point"), std::string::npos) << w.why;
  EXPECT_NE(r.message.find("sliver"), std::string::npos) << r.message;
  for (size_t k = 1; k < r.warnings.size(); ++k)
    EXPECT_LE(r.warnings[k - 1].quality, r.warnings[k].quality);
}

TEST(QualityWarnings, AQualityFloorMakesItIncompleteAndCommitsNothing) {
  AlignOptions o;
  o.min_quality = 0.3;
  Aligner al(triangulated_grid(20, 20, 0, 1, 0, 1), o);
  const AlignReport r = al.align({close_pair()});
  EXPECT_EQ(r.status, AlignStatus::Incomplete);
  EXPECT_NE(r.message.find("below the floor 0.3"), std::string::npos) << r.message;
  EXPECT_FALSE(al.state().aligned);  // nothing committed
}

TEST(QualityWarnings, AGoodAlignmentHasNone) {
  Aligner al(triangulated_grid(30, 30, 0, 1, 0, 1));
  const AlignReport r = al.align({circle("c", {0.5, 0.5}, 0.27, 24)});
  ASSERT_EQ(r.status, AlignStatus::Aligned);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_TRUE(r.message.empty());
}

// On a surface a warning says where the triangle is on it, in space, not
// its shadow in the curves' plane (issue 27, finding 4).
TEST(QualityWarnings, OnASurfaceTheyAreWhereTheTriangleIs) {
  AlignOptions o;
  o.min_quality = 0.9;  // every triangle of the sphere near the cap is below it
  Aligner al(sphere_mesh(3), o);
  const Alignment a = al.solve({sphere_cap_curve()}, Start::Cold);
  const AlignReport& r = a.report;
  ASSERT_FALSE(r.warnings.empty());
  Mesh m = al.reference();
  m.nodes = a.state.positions;
  for (const QualityWarning& w : r.warnings) {
    const Triangle& t = m.triangles[w.triangle];
    const Vec3 centroid = (m.nodes[t[0]] + m.nodes[t[1]] + m.nodes[t[2]]) / 3.0;
    EXPECT_LT((w.where - centroid).norm(), 1e-12) << w.triangle;
    EXPECT_FALSE(w.sliver) << w.triangle;  // below the floor, not a sliver
  }
}
