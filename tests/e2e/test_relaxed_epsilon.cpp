// A step that the default epsilon cannot align: step 1 of the soak
// (scripts/soak, seed 1), a blob with a bar across it on a jittered grid.
// With epsilon 0.3 the sigma > epsilon test keeps every node out of two
// short arcs of the blob; the step's last resort, one more cold solve with
// epsilon relaxed, covers them.
#include <gtest/gtest.h>

#include <string>

#include "e2e_support.hpp"
#include "ralign/io/curve_json.hpp"
#include "ralign/io/mesh_io.hpp"

namespace ralign::e2e {
namespace {

std::string data(const std::string& name) {
  return std::string(RALIGN_SOURCE_DIR) + "/tests/e2e/data/" + name;
}

}  // namespace

TEST(RelaxedEpsilon, AStepTheDefaultEpsilonLeavesIncompleteIsCoveredWithALooserOne) {
  const Mesh mesh = io::read_mesh(data("soak_grid.obj")).mesh;
  const std::vector<CurveSpec> curves = io::read_curve_document(data("soak_step1.json")).curves;

  AlignOptions strict;
  strict.tuning.relaxed_epsilon = 1;  // the last resort off
  Aligner without(mesh, strict);
  const AlignReport before = without.align(curves);
  ASSERT_EQ(before.status, AlignStatus::Incomplete) << "the case no longer needs the last resort";
  EXPECT_FALSE(before.relaxed_epsilon);

  Aligner al(mesh);
  const AlignReport r = al.align(curves);
  EXPECT_TRUE(r.relaxed_epsilon);
  const Figures f = expect_aligned("soak step 1", mesh, al, r);
  EXPECT_GE(f.min_quality, 0.2);
}

}  // namespace ralign::e2e

namespace ralign::e2e {

// Issue 27, finding 7: with a quality floor no attempt reaches, the step
// returns its best mesh (every curve covered, with epsilon relaxed), not the
// first attempt's mesh with a curve uncovered, and says why it relaxed.
TEST(RelaxedEpsilon, BelowAFloorNoAttemptReachesTheBestMeshIsReturned) {
  const Mesh mesh = io::read_mesh(data("soak_grid.obj")).mesh;
  const std::vector<CurveSpec> curves = io::read_curve_document(data("soak_step1.json")).curves;
  AlignOptions floor;
  floor.min_quality = 0.3;
  Aligner al(mesh, floor);
  const Step s = al.step(curves, Start::Cold);
  EXPECT_EQ(s.report.status, AlignStatus::Incomplete);
  for (const CurveReport& c : s.report.curves) EXPECT_EQ(c.coverage, 1.0) << c.id;
  EXPECT_TRUE(s.report.relaxed_epsilon);
  EXPECT_NE(s.report.relaxed_reason.find("uncovered"), std::string::npos)
      << s.report.relaxed_reason;
  EXPECT_NE(s.report.message.find("below the floor"), std::string::npos) << s.report.message;
  for (const QualityWarning& w : s.report.warnings) EXPECT_FALSE(w.sliver) << w.triangle;
}

}  // namespace ralign::e2e
