// The Turek-Hron flag through the real server: a Track stream of the
// FSI2-like swing on the project's channel mesh, every step aligned, the
// flag's ends on the cylinder (the wall), no sliver warning, and the
// positions the deltas give on the reference boundary.
#include <cmath>

#include "ralign/demo_cases.hpp"
#include "ralign/io/mesh_io.hpp"
#include "support.hpp"

namespace ralign::test {
namespace {

using TurekHronSessionTest = ServiceTest;

TEST_F(TurekHronSessionTest, TheBendingFlagStreamsAligned) {
  const Mesh mesh =
      io::read_mesh(std::string(RALIGN_SOURCE_DIR) + "/examples/meshes/turek_hron.msh").mesh;
  const std::string id = create_session(*stub_, mesh);
  TrackStream track(*stub_);
  double worst = 1;
  for (int k = 0; k <= 45; ++k) {
    v1::StepResult r;
    ASSERT_TRUE(track.step(
        frame(k == 0 ? id : "", k, {turek_hron_flag(turek_hron_deflection(k))}, true), &r));
    ASSERT_EQ(r.status(), v1::StepResult::ALIGNED) << "step " << k << ": " << r.message();
    EXPECT_EQ(r.report().warnings_size(), 0) << "step " << k;
    EXPECT_EQ(r.report().quality_after().inverted(), 0);
    worst = std::min(worst, r.report().quality_after().min());
    // The outline's two ends: nodes on the cylinder.
    const v1::CurveReport& flag = r.report().curves(0);
    for (int v : {flag.nodes(0), flag.nodes(flag.nodes_size() - 1)}) {
      const double x = r.positions(3 * v), y = r.positions(3 * v + 1);
      EXPECT_NEAR(std::hypot(x - 0.2, y - 0.2), 0.05, 1e-4) << "step " << k;
    }
  }
  EXPECT_TRUE(track.finish().ok());
  EXPECT_GE(worst, 0.3);
}

}  // namespace
}  // namespace ralign::test
