// The NACA0012 background grid of shared/bench in its five formats: the same
// 4316 nodes and 8364 triangles whichever file is read.
#include <cmath>

#include "io_test_support.hpp"

namespace ralign::io {
namespace {

std::filesystem::path grid_dir() { return test::shared_dir() / "bench" / "naca0012"; }

class SharedGrid : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(grid_dir() / "grid.msh") ||
        !std::filesystem::exists(grid_dir() / GetParam())) {
      GTEST_SKIP() << "no shared benchmark grid at " << grid_dir();
    }
  }
};

TEST_P(SharedGrid, SameMeshAsGmsh41) {
  const ReadResult reference = read_mesh((grid_dir() / "grid.msh").string());
  ASSERT_EQ(reference.mesh.num_nodes(), 4316);
  ASSERT_EQ(reference.mesh.num_triangles(), 8364);
  EXPECT_EQ(reference.inverted, 0);

  const ReadResult r = read_mesh((grid_dir() / GetParam()).string());
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.flipped, reference.flipped);
  EXPECT_EQ(r.inverted, 0);
  ASSERT_EQ(r.mesh.num_nodes(), 4316);
  ASSERT_EQ(r.mesh.num_triangles(), 8364);
  for (int i = 0; i < r.mesh.num_nodes(); ++i) {
    ASSERT_LE((r.mesh.nodes[i] - reference.mesh.nodes[i]).cwiseAbs().maxCoeff(), 1e-12)
        << "node " << i;
  }
  EXPECT_EQ(r.mesh.triangles, reference.mesh.triangles);
}

INSTANTIATE_TEST_SUITE_P(Naca0012, SharedGrid,
                         ::testing::Values("grid.msh", "grid_msh22.msh", "grid.vtk", "grid.obj",
                                           "grid.off"),
                         [](const auto& info) {
                           std::string name = info.param;
                           for (char& c : name) {
                             if (c == '.') c = '_';
                           }
                           return name;
                         });

TEST(SharedGridRewrite, ThroughEveryWriterBitIdentical) {
  if (!std::filesystem::exists(grid_dir() / "grid.msh")) GTEST_SKIP() << "no shared benchmark grid";
  const Mesh mesh = read_mesh((grid_dir() / "grid.msh").string()).mesh;
  for (MeshFormat f :
       {MeshFormat::Gmsh, MeshFormat::Vtk, MeshFormat::Vtu, MeshFormat::Obj, MeshFormat::Off}) {
    test::expect_same_bits(mesh, parse_mesh(format_mesh(mesh, f), f, "rewrite").mesh);
  }
}

}  // namespace
}  // namespace ralign::io
