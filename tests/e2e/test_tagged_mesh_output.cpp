// Issue 27, finding 1: a Gmsh mesh with physical groups through `ralign
// align` comes back a file the solver can still use. Gmsh's own reader
// (python3-gmsh, tests/io/data/gmsh_dump.py) finds in the aligned MSH every
// physical group, name and boundary element of the input (tests/io/data/
// tagged_channel*.msh: 5 names, 70 boundary lines, a point), with the
// boundary elements' nodes where the aligned mesh has them, which sliding
// boundary nodes moved. A VTU output says what it cannot keep.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "e2e_support.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/io/mesh_io.hpp"

namespace ralign::e2e {
namespace {

namespace fs = std::filesystem;

fs::path data_dir() { return fs::path(RALIGN_SOURCE_DIR) / "tests" / "io" / "data"; }

std::optional<nlohmann::json> gmsh_reads(const fs::path& mesh, const fs::path& dir) {
  const fs::path out = dir / (mesh.filename().string() + ".json");
  const std::string cmd = "/usr/bin/python3 " + quote(data_dir() / "gmsh_dump.py") + " " +
                          quote(mesh) + " " + quote(out) + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  if (WIFEXITED(status) && WEXITSTATUS(status) == 77) return std::nullopt;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
  return nlohmann::json::parse(read_text(out));
}

class TaggedMeshOutput : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    dir_ = make_temp_dir("ralign-tagged-");
    fs::copy_file(data_dir() / GetParam(), dir_ / "case.msh");
    // A circle in the channel behind the cylinder.
    nlohmann::json points = nlohmann::json::array();
    for (int k = 0; k < 24; ++k) {
      const double t = 2 * M_PI * k / 24;
      points.push_back({1.4 + 0.2 * std::cos(t), 0.5 + 0.2 * std::sin(t)});
    }
    write_text(dir_ / "disc.json",
               nlohmann::json{{"curves", {{{"id", "disc"}, {"points", points}, {"closed", true}}}}}
                   .dump());
  }
  void TearDown() override { fs::remove_all(dir_); }

  RunResult align(const std::string& out) {
    return run_ralign("align --mesh case.msh --curves disc.json --slide-boundary --out " + out,
                      dir_);
  }
  fs::path dir_;
};

TEST_P(TaggedMeshOutput, GmshFindsEveryGroupAndBoundaryElement) {
  const std::optional<nlohmann::json> in = gmsh_reads(dir_ / "case.msh", dir_);
  if (!in) GTEST_SKIP() << "no gmsh module in /usr/bin/python3 (Debian: python3-gmsh)";
  const RunResult msh = align("aligned.msh");
  ASSERT_EQ(msh.exit_code, 0) << msh.err;
  EXPECT_EQ(msh.err.find("not written"), std::string::npos) << msh.err;  // MSH keeps everything
  const RunResult vtu = align("aligned.vtu");
  ASSERT_EQ(vtu.exit_code, 0) << vtu.err;
  EXPECT_NE(vtu.err.find("physical groups and names are not written to VTU"), std::string::npos)
      << vtu.err;

  const std::optional<nlohmann::json> out = gmsh_reads(dir_ / "aligned.msh", dir_);
  ASSERT_TRUE(out);
  EXPECT_EQ((*out)["groups"], (*in)["groups"]);
  EXPECT_EQ((*out)["elements"], (*in)["elements"]);
  ASSERT_EQ((*in)["groups"].size(), 6u);

  // Node by node (the input's tag of node i), Gmsh's position in the
  // aligned MSH is the aligned VTU's.
  const io::ReadResult input = io::read_mesh((dir_ / "case.msh").string());
  const Mesh aligned = io::read_mesh((dir_ / "aligned.vtu").string()).mesh;
  ASSERT_EQ(aligned.num_nodes(), input.mesh.num_nodes());
  int moved_boundary = 0;
  std::vector<char> on_boundary(input.mesh.nodes.size(), 0);
  for (const io::FileElement& e : input.extras.other_elements)
    for (int n : e.nodes) on_boundary[n] = 1;
  for (int i = 0; i < aligned.num_nodes(); ++i) {
    const nlohmann::json& x = (*out)["nodes"][std::to_string(input.extras.gmsh.node_tags[i])];
    for (int k = 0; k < 3; ++k) EXPECT_EQ(x[k].get<double>(), aligned.nodes[i][k]) << "node " << i;
    if (on_boundary[i] && (aligned.nodes[i] - input.mesh.nodes[i]).norm() > 1e-6) ++moved_boundary;
  }
  EXPECT_GT(moved_boundary, 0) << "no boundary node slid: the test would not see stale nodes";
}

INSTANTIATE_TEST_SUITE_P(TaggedChannel, TaggedMeshOutput,
                         ::testing::Values("tagged_channel.msh", "tagged_channel_22.msh"),
                         [](const auto& info) {
                           return std::string(info.param).find("_22") == std::string::npos
                                      ? std::string("msh41")
                                      : std::string("msh22");
                         });

// Finding 2: a mesh given clockwise comes back clockwise (every triangle
// as given), not silently reversed.
TEST(GivenOrderThroughAlign, ClockwiseMeshComesBackClockwise) {
  const fs::path dir = make_temp_dir("ralign-clockwise-");
  Mesh grid = triangulated_grid(12, 12, 0.0, 1.0, 0.0, 1.0);
  for (Triangle& t : grid.triangles) std::swap(t[1], t[2]);
  io::write_mesh((dir / "cw.obj").string(), grid);
  write_text(dir / "c.json",
             R"({"curves": [{"id": "c", "closed": true, "points": [[0.3, 0.3], [0.7, 0.3],)"
             R"( [0.7, 0.7], [0.3, 0.7]], "corners": [0, 1, 2, 3]}]})");
  const RunResult r = run_ralign("align --mesh cw.obj --curves c.json --out out.obj", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const io::ReadResult out = io::read_mesh((dir / "out.obj").string());
  EXPECT_EQ(out.flipped, grid.num_triangles());  // every one clockwise again
  const std::string text = read_text(dir / "out.obj");
  const Triangle& t = grid.triangles[7];
  EXPECT_NE(text.find("f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
                      std::to_string(t[2] + 1) + "\n"),
            std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ralign::e2e
