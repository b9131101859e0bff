// Surfaces reported on the surface (issue 27, finding 4): a closed surface
// read from a file has no inverted triangle for facing away from z; what
// `ralign quality` says of an aligned surface is what the alignment
// reported; the output carries the quality the alignment measured and
// displacement_z; a surface run stops when nothing moves, as a plane run
// does, not at --max-iterations.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "e2e_support.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/io/mesh_io.hpp"
#include "ralign/quality.hpp"

namespace ralign::e2e {
namespace {

namespace fs = std::filesystem;

// A closed body that is not a sphere: an ellipsoid with two bumps, from an
// icosphere (unit normals outward, 2,562 nodes at level 4).
Mesh blob(int levels) {
  Mesh m = sphere_mesh(levels);
  for (Vec3& p : m.nodes) {
    const double bump = 1 + 0.15 * std::exp(-4 * (p - Vec3(0.6, 0.3, 0.7)).squaredNorm()) +
                        0.1 * std::exp(-5 * (p - Vec3(-0.5, -0.6, -0.4)).squaredNorm());
    p = Vec3(1.3 * p.x(), 0.9 * p.y(), 0.8 * p.z()) * bump;
  }
  return m;
}

class SurfaceReports : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = make_temp_dir("ralign-surface-");
    io::write_mesh((dir_ / "blob.obj").string(), blob(4));
    // A closed curve in z = 0 lifted onto the blob's upper side.
    nlohmann::json pts = nlohmann::json::array();
    for (int k = 0; k < 24; ++k)
      pts.push_back({0.55 * std::cos(2 * M_PI * k / 24), 0.4 * std::sin(2 * M_PI * k / 24)});
    write_text(
        dir_ / "cap.json",
        nlohmann::json{{"curves", {{{"id", "cap"}, {"points", pts}, {"closed", true}}}}}.dump());
  }
  void TearDown() override { fs::remove_all(dir_); }
  RunResult run(const std::string& args) { return run_ralign(args, dir_); }
  nlohmann::json quality_of(const std::string& args) {
    const RunResult r = run("quality --json " + args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out)["quality"];
  }
  fs::path dir_;
};

TEST_F(SurfaceReports, AClosedSurfaceHasNoInvertedTriangleWhenRead) {
  const io::ReadResult in = io::read_mesh((dir_ / "blob.obj").string());
  EXPECT_EQ(in.inverted, 0);
  for (const std::string& w : in.warnings) EXPECT_EQ(w.find("inverted"), std::string::npos) << w;
  const nlohmann::json q = quality_of("blob.obj");
  EXPECT_EQ(q["inverted"], 0);
  EXPECT_GT(q["min"].get<double>(), 0.5);
}

TEST_F(SurfaceReports, QualityOfAnAlignedSurfaceIsWhatTheAlignmentReported) {
  const RunResult r = run("align --mesh blob.obj --curves cap.json --out out.vtu --report r.json");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json rep = nlohmann::json::parse(read_text(dir_ / "r.json"));
  const nlohmann::json& after = rep["quality_after"];
  for (const std::string& reference : {std::string(), std::string("--reference blob.obj ")}) {
    const nlohmann::json q = quality_of(reference + "out.vtu");
    EXPECT_EQ(q["inverted"], 0) << reference;
    EXPECT_EQ(q["count"], after["count"]) << reference;
    EXPECT_NEAR(q["min"].get<double>(), after["min"].get<double>(), 1e-9) << reference;
    EXPECT_NEAR(q["mean"].get<double>(), after["mean"].get<double>(), 1e-9) << reference;
  }
  // The output's fields: the quality the alignment measured (on the
  // surface), and the displacement in z, where the nodes moved.
  const std::string vtu = read_text(dir_ / "out.vtu");
  EXPECT_NE(vtu.find("Name=\"displacement_z\""), std::string::npos);
  const Mesh in = io::read_mesh((dir_ / "blob.obj").string()).mesh;
  const Mesh out = io::read_mesh((dir_ / "out.vtu").string()).mesh;
  double moved_z = 0;
  for (int v = 0; v < in.num_nodes(); ++v)
    moved_z = std::max(moved_z, std::abs(out.nodes[v].z() - in.nodes[v].z()));
  EXPECT_GT(moved_z, 1e-3);
  const QualitySummary on_surface = summarize_quality(mesh_qualities(out, in));
  EXPECT_EQ(on_surface.inverted, 0);
  EXPECT_NEAR(on_surface.min, after["min"].get<double>(), 1e-9);
}

// The whole blob is smoothed, slowly: given room (60 sweeps) the run stops
// when no node moves more than the plane's tolerance, well before the cap.
TEST_F(SurfaceReports, ASurfaceRunStopsWhenNothingMoves) {
  const RunResult r = run(
      "align --mesh blob.obj --curves cap.json --out out.obj --report r.json --max-iterations 60");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json rep = nlohmann::json::parse(read_text(dir_ / "r.json"));
  EXPECT_LT(rep["iterations"].get<int>(), 50);
  EXPECT_GE(rep["quality_after"]["mean"].get<double>(),
            rep["quality_before"]["mean"].get<double>() - 1e-3);
  std::printf("[ figures  ] blob cap: %d sweeps, min q %.3f -> %.3f, mean %.4f -> %.4f\n",
              rep["iterations"].get<int>(), rep["quality_before"]["min"].get<double>(),
              rep["quality_after"]["min"].get<double>(),
              rep["quality_before"]["mean"].get<double>(),
              rep["quality_after"]["mean"].get<double>());
}

}  // namespace
}  // namespace ralign::e2e
