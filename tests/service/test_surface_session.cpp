// A session on a surface mesh tracks a curve moving on it (section 4.4):
// the terrain of the surface demo, a contour curve drawn in a plane given on
// the wire, every step aligned with every node still on the terrain.
#include <cmath>

#include "ralign/demo_cases.hpp"
#include "support.hpp"

namespace ralign::test {
namespace {

using SurfaceSessionTest = ServiceTest;

TEST_F(SurfaceSessionTest, TracksAContourMovingOnATerrain) {
  const Mesh terrain = terrain_mesh(30);
  const std::string session = create_session(*stub_, terrain);
  CurveSpec contour = terrain_curves()[0];
  contour.plane.origin = Vec3(0, 0, -1);  // any plane below the terrain, normal +z
  for (int step = 0; step < 4; ++step) {
    v1::StepResult r;
    ASSERT_TRUE(aligned(*stub_, session, {contour}, step, 0, &r, true)) << "step " << step;
    EXPECT_EQ(r.report().quality_after().inverted(), 0);
    ASSERT_EQ(r.positions_size(), 3 * terrain.num_nodes());
    // Nodes that moved stay on the terrain: at grid nodes the surface is
    // exact, elsewhere within the piecewise-linear error of the test height.
    for (int v = 0; v < terrain.num_nodes(); ++v) {
      const double x = r.positions(3 * v), y = r.positions(3 * v + 1), z = r.positions(3 * v + 2);
      EXPECT_NEAR(z, terrain_height(x, y), 5e-3) << "node " << v;
    }
    for (Vec2& p : contour.points) p.x() += 0.01;
  }
  // A plane over which the curve cannot be lifted is refused with its name.
  contour.plane.origin = Vec3(0, 0, 1);
  v1::StepResult r;
  const grpc::Status s = align(*stub_, session, {contour}, 10, 0, &r);
  const bool refused = !s.ok() || r.status() == v1::StepResult::REJECTED;
  EXPECT_TRUE(refused);
  EXPECT_NE((s.ok() ? r.message() : s.error_message()).find("contour"), std::string::npos);
}

}  // namespace
}  // namespace ralign::test
