// Tetrahedral meshes aligned to interior surfaces (TetAligner, ralign align
// --surfaces), on the shipped Gmsh cube that does not conform to them
// (examples/meshes/tets: made by make_tet_cases.py) and hand-made inputs.
// What every case must hold: no inverted tetrahedron, a report that agrees
// with the mesh it returns, the surfaces' nodes on the smooth surface, and
// refusals that name what and where. tests/tets/align_cases.py judges every
// case against issue 25's full definition with an independent checker.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <string>

#include "e2e_support.hpp"
#include "metric/tet_quality.hpp"
#include "ralign/errors.hpp"
#include "ralign/io/surface_json.hpp"
#include "ralign/io/volume_mesh_io.hpp"
#include "ralign/tet_aligner.hpp"
#include "surfaces/smooth_surface.hpp"

namespace ralign::e2e {
namespace {

const std::string kCases = std::string(RALIGN_SOURCE_DIR) + "/examples/meshes/tets";

TetMesh cube() { return io::read_volume_mesh(kCases + "/cube.msh").mesh; }

SurfaceDocument surfaces(const std::string& name) {
  return io::read_surface_document(kCases + "/" + name + "_coarse.json");
}

// The report against the state: qualities recounted, on-surface nodes on
// the smooth surface to 1e-9 of the mean edge.
void expect_consistent(const TetAligner& al, const Alignment& a, const SurfaceDocument& doc) {
  const TetMesh& ref = al.reference();
  int inverted = 0;
  for (const Tet& t : ref.tets)
    inverted += !(tet_sigma(a.state.positions[t[0]], a.state.positions[t[1]],
                            a.state.positions[t[2]], a.state.positions[t[3]]) > 0);
  EXPECT_EQ(inverted, 0);
  EXPECT_EQ(a.report.quality_after.inverted, inverted);
  std::vector<SmoothSurface> smooth;
  for (const SurfaceSpec& s : doc.surfaces) smooth.emplace_back(s);
  int on = 0;
  for (std::size_t v = 0; v < a.state.positions.size(); ++v) {
    if (!is_curve_role(a.state.role[v])) continue;
    ++on;
    const SmoothSurface& s = smooth[a.state.place[v].curve];
    EXPECT_LT(s.closest(a.state.positions[v]).distance, 1e-9 * 0.1) << "node " << v;
  }
  int reported = 0;
  for (const SurfaceReport& r : a.report.surfaces) reported += r.nodes_on_surface;
  EXPECT_EQ(on, reported);
}

TEST(TetAlignment, TwoSpheresOneAndAHalfElementsApartAreAligned) {
  TetAligner al(cube());
  const SurfaceDocument doc = surfaces("two_spheres");
  const Alignment a = al.solve(doc.surfaces);
  EXPECT_EQ(a.report.status, AlignStatus::Aligned) << a.report.message;
  ASSERT_EQ(a.report.surfaces.size(), 2u);
  for (const SurfaceReport& r : a.report.surfaces) {
    EXPECT_TRUE(r.watertight) << r.id;
    EXPECT_EQ(r.euler, 2) << r.id;
    EXPECT_EQ(r.crossing_tets, 0) << r.id;
    EXPECT_EQ(r.coverage, 1.0) << r.id;
  }
  expect_consistent(al, a, doc);
  EXPECT_GT(a.report.quality_after.mean, a.report.quality_before.mean - 0.02);
}

TEST(TetAlignment, ASphereIsCoveredWithNothingInvertedAndTheReportSaysWhatIsLeft) {
  TetAligner al(cube());
  const SurfaceDocument doc = surfaces("sphere");
  const Alignment a = al.solve(doc.surfaces);
  ASSERT_EQ(a.report.surfaces.size(), 1u);
  const SurfaceReport& r = a.report.surfaces[0];
  EXPECT_EQ(r.crossing_tets, 0);
  EXPECT_EQ(r.crossing_edges, 0);
  EXPECT_EQ(r.coverage, 1.0);
  EXPECT_EQ(r.euler, 2);
  // Aligned only when watertight; otherwise incomplete, saying so.
  EXPECT_EQ(a.report.status == AlignStatus::Aligned, r.watertight) << a.report.message;
  if (!r.watertight) {
    EXPECT_NE(a.report.message.find("watertight"), std::string::npos);
  }
  expect_consistent(al, a, doc);
}

// The box's flat faces take tetrahedra with all four nodes on one face:
// not inverted, but of no volume, and never called a success.
TEST(TetAlignment, FlatTetrahedraAreNeverCalledAligned) {
  TetAligner al(cube());
  const Alignment a = al.solve(surfaces("box").surfaces);
  EXPECT_EQ(a.report.quality_after.inverted, 0);
  const double flat = AlignOptions{}.tuning.flat_quality;
  if (a.report.quality_after.min < flat) {
    EXPECT_EQ(a.report.status, AlignStatus::Incomplete);
    EXPECT_NE(a.report.message.find("flat"), std::string::npos) << a.report.message;
  } else {
    EXPECT_EQ(a.report.status, AlignStatus::Aligned) << a.report.message;
  }
}

TEST(TetAlignment, ASurfaceOutsideTheMeshIsRefusedNamingItsVertex) {
  TetAligner al(cube());
  SurfaceDocument doc = surfaces("sphere");
  doc.surfaces[0].triangulation.nodes[3] += Vec3(2, 0, 0);
  try {
    al.solve(doc.surfaces);
    FAIL() << "accepted a surface outside the mesh";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("outside the mesh"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(al.state().aligned);
}

TEST(TetAlignment, ASurfaceGivenTwiceIsRefused) {
  TetAligner al(cube());
  const SurfaceDocument doc = surfaces("sphere");
  EXPECT_THROW(al.solve({doc.surfaces[0], doc.surfaces[0]}), InputError);
}

class RalignTets : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("ralign_tets_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  RunResult run(const std::string& args) { return run_ralign(args, dir_); }
  std::filesystem::path dir_;
};

TEST_F(RalignTets, AlignWritesTheMeshWithItsFieldsTheReportAndACutPicture) {
  const RunResult r =
      run("align --mesh " + quote(kCases + "/cube.msh") + " --surfaces " +
          quote(kCases + "/two_spheres_coarse.json") +
          " --out out.vtu --report report.json --picture cut.svg --log-level error");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  const std::string vtu = read_text(dir_ / "out.vtu");
  for (const char* field : {"on_surface", "role", "displacement_x", "displacement_z", "quality"})
    EXPECT_NE(vtu.find(std::string("Name=\"") + field + "\""), std::string::npos) << field;
  const nlohmann::json report = nlohmann::json::parse(read_text(dir_ / "report.json"));
  EXPECT_EQ(report["status"], "aligned");
  EXPECT_EQ(report["surfaces"].size(), 2u);
  EXPECT_EQ(report["input"]["tetrahedra"], cube().num_tets());
  EXPECT_NE(read_text(dir_ / "cut.svg").find("<svg"), std::string::npos);
}

TEST_F(RalignTets, CurvesForATetrahedralMeshAndSurfacesForATriangleMeshAreBadInput) {
  const RunResult curves =
      run("align --mesh " + quote(kCases + "/cube.msh") + " --curves c.json --out out.vtu");
  EXPECT_EQ(curves.exit_code, 2) << curves.err;
  EXPECT_NE(curves.err.find("tetrahedral mesh"), std::string::npos) << curves.err;
  const RunResult neither = run("align --mesh " + quote(kCases + "/cube.msh") + " --out out.vtu");
  EXPECT_EQ(neither.exit_code, 2) << neither.err;
  EXPECT_NE(neither.err.find("--surfaces"), std::string::npos) << neither.err;
}

}  // namespace
}  // namespace ralign::e2e
