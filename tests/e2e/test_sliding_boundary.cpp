// With boundary nodes sliding along the straight sides of the domain, the
// paper's NACA0012 set-up reaches its mean quality (0.875): the mesh can
// shear towards equilateral triangles. Boundary nodes stay on their sides
// and the four corners stay put.
#include <gtest/gtest.h>

#include <cmath>

#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"
#include "step/aligner_impl.hpp"

namespace ralign {
namespace {

TEST(SlidingBoundary, PaperMeanQualityIsReached) {
  const Mesh grid = naca0012_grid();
  for (const double aoa : {0.0, 30.0}) {
    AlignOptions o;
    o.slide_boundary = true;
    o.max_iterations = 200;
    Aligner al(grid, o);
    const AlignReport r = al.align({naca0012_curve(aoa, false)});
    ASSERT_EQ(r.status, AlignStatus::Aligned) << r.message;
    EXPECT_DOUBLE_EQ(r.curves[0].coverage, 1.0);
    EXPECT_EQ(r.quality_after.inverted, 0);
    EXPECT_GE(r.quality_after.mean, 0.875) << aoa;
    EXPECT_GE(r.quality_after.min, aoa == 0 ? 0.357 : 0.43) << aoa;
    const Mesh m = al.current_mesh();
    const double x0 = -0.5, x1 = 1.55, y0 = -0.6375, y1 = 0.6375;
    for (int v = 0; v < m.num_nodes(); ++v) {
      if (!al.impl().ref.topo.is_boundary_node[v]) continue;
      const Vec3& ref = grid.nodes[v];
      const Vec3& now = m.nodes[v];
      auto on = [](double a, double b) { return std::abs(a - b) < 1e-12; };
      const bool vertical_side = on(ref.x(), x0) || on(ref.x(), x1);
      const bool horizontal_side = on(ref.y(), y0) || on(ref.y(), y1);
      if (vertical_side && horizontal_side) {
        EXPECT_EQ(now, ref) << "corner " << v;
      } else if (vertical_side) {
        EXPECT_NEAR(now.x(), ref.x(), 1e-12) << "node " << v;
      } else {
        EXPECT_NEAR(now.y(), ref.y(), 1e-12) << "node " << v;
      }
    }
  }
}

}  // namespace
}  // namespace ralign
