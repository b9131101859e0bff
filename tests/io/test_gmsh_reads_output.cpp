// Gmsh's own reader (python3-gmsh, tests/io/data/gmsh_dump.py) on ralign's
// MSH output of Gmsh-made tagged meshes (tests/io/data/make_tagged_meshes.py):
// every physical group, name and element (boundary lines, points,
// boundary triangles, with their tags and their nodes in order) is what
// Gmsh finds in the input, and every node is where the moved mesh has it.
// Skipped when /usr/bin/python3 has no gmsh module.
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>

#include "io_test_support.hpp"
#include "ralign/io/volume_mesh_io.hpp"

namespace ralign::io {
namespace {

namespace fs = std::filesystem;

fs::path data_dir() { return fs::path(RALIGN_SOURCE_DIR) / "tests" / "io" / "data"; }

// What Gmsh reads in `mesh`; nullopt (the test skips) without python3-gmsh.
std::optional<nlohmann::json> gmsh_reads(const fs::path& mesh, const fs::path& dir) {
  const fs::path out = dir / (mesh.filename().string() + ".json");
  const std::string cmd = "/usr/bin/python3 " + (data_dir() / "gmsh_dump.py").string() + " '" +
                          mesh.string() + "' '" + out.string() + "' > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  if (WIFEXITED(status) && WEXITSTATUS(status) == 77) return std::nullopt;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd << " failed";
  std::ifstream in(out);
  return nlohmann::json::parse(in);
}

// A smooth motion of every node, boundary nodes included, as an alignment
// that slides them would give.
Vec3 moved(const Vec3& p) {
  return p + Vec3(0.01 * std::sin(3 * p.y() + p.z()), 0.01 * std::sin(2 * p.x()),
                  p.z() == 0 ? 0.0 : 0.005 * std::cos(p.x()));
}

// Groups and elements alike in Gmsh's reading of input and output; every
// output node at the moved position of the input node of its tag.
void expect_gmsh_finds_the_input(const nlohmann::json& in, const nlohmann::json& out,
                                 const std::vector<Vec3>& nodes,
                                 const std::vector<long long>& tags) {
  EXPECT_EQ(out["groups"], in["groups"]);
  EXPECT_EQ(out["elements"], in["elements"]);
  ASSERT_EQ(out["nodes"].size(), nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const nlohmann::json& x = out["nodes"][std::to_string(tags[i])];
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(test::bits(x[k].get<double>()), test::bits(nodes[i][k])) << "node tag " << tags[i];
  }
  // The boundary is there: line (or triangle) elements in named groups.
  std::size_t boundary = 0;
  for (const auto& e : in["elements"])
    if (e["dim"].get<int>() < 2 || e["type"].get<int>() == 2) boundary += e["tags"].size();
  EXPECT_GT(boundary, 50u);
}

class GmshReadsOutput : public ::testing::TestWithParam<const char*> {};

TEST_P(GmshReadsOutput, TriangleMeshKeepsEveryGroupAndBoundaryElement) {
  const fs::path input = data_dir() / GetParam();
  const fs::path dir = test::scratch_dir(std::string("gmsh_reads_") + GetParam());
  const std::optional<nlohmann::json> in = gmsh_reads(input, dir);
  if (!in) GTEST_SKIP() << "no gmsh module in /usr/bin/python3 (Debian: python3-gmsh)";
  ReadResult r = read_mesh(input.string());
  EXPECT_GT(r.extras.other_elements.size(), 50u);
  for (Vec3& p : r.mesh.nodes) p = moved(p);
  const fs::path output = dir / "aligned.msh";
  write_mesh(output.string(), r.mesh, {}, r.extras);
  const std::optional<nlohmann::json> out = gmsh_reads(output, dir);
  ASSERT_TRUE(out);
  expect_gmsh_finds_the_input(*in, *out, r.mesh.nodes, r.extras.gmsh.node_tags);
  EXPECT_EQ((*in)["groups"].size(), 6u);  // 5 named and the unnamed point group
}

INSTANTIATE_TEST_SUITE_P(TaggedChannel, GmshReadsOutput,
                         ::testing::Values("tagged_channel.msh", "tagged_channel_22.msh"),
                         [](const auto& info) {
                           return std::string(info.param).find("_22") == std::string::npos
                                      ? std::string("msh41")
                                      : std::string("msh22");
                         });

TEST(GmshReadsVolumeOutput, TetrahedralMeshKeepsBoundaryTriangles) {
  const fs::path input = data_dir() / "tagged_cube.msh";
  const fs::path dir = test::scratch_dir("gmsh_reads_cube");
  const std::optional<nlohmann::json> in = gmsh_reads(input, dir);
  if (!in) GTEST_SKIP() << "no gmsh module in /usr/bin/python3 (Debian: python3-gmsh)";
  VolumeReadResult r = read_volume_mesh(input.string());
  for (Vec3& p : r.mesh.nodes) p = moved(p);
  const fs::path output = dir / "aligned.msh";
  write_mesh(output.string(), r.mesh, {}, r.extras);
  const std::optional<nlohmann::json> out = gmsh_reads(output, dir);
  ASSERT_TRUE(out);
  expect_gmsh_finds_the_input(*in, *out, r.mesh.nodes, r.extras.gmsh.node_tags);
  EXPECT_EQ((*in)["groups"].size(), 4u);
}

// Gmsh reads the 2.2 file converted to 4.1 with the same groups (its
// entities are the 2.2 elementary tags).
TEST(GmshReadsConvertedOutput, Msh22WrittenAs41) {
  const fs::path input = data_dir() / "tagged_channel_22.msh";
  const fs::path dir = test::scratch_dir("gmsh_reads_converted");
  const std::optional<nlohmann::json> in = gmsh_reads(input, dir);
  if (!in) GTEST_SKIP() << "no gmsh module in /usr/bin/python3 (Debian: python3-gmsh)";
  ReadResult r = read_mesh(input.string());
  r.extras.gmsh.version = MshVersion::V41;
  EXPECT_TRUE(unwritten_extras(r.extras, MeshFormat::Gmsh).empty());
  const fs::path output = dir / "as41.msh";
  write_mesh(output.string(), r.mesh, {}, r.extras);
  const std::optional<nlohmann::json> out = gmsh_reads(output, dir);
  ASSERT_TRUE(out);
  EXPECT_EQ((*out)["groups"], (*in)["groups"]);
  EXPECT_EQ((*out)["elements"], (*in)["elements"]);
}

}  // namespace
}  // namespace ralign::io
