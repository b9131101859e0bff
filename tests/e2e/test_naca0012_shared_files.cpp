// The NACA0012 case from the shared benchmark files (shared/bench/naca0012):
// grid.msh with each of the four curve documents, through ralign::io.
// Skipped when the shared folder is not there (a user's machine).
#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>

#include "e2e_support.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/io/curve_json.hpp"
#include "ralign/io/mesh_io.hpp"

namespace ralign::e2e {
namespace {

const std::filesystem::path kNaca = std::filesystem::path(RALIGN_SHARED_DIR) / "bench" / "naca0012";

struct SharedCase {
  const char* file;
  double aoa;
  bool sharp;
  double min_quality;  // what we must reach (see test_naca0012_in_memory.cpp)
};

// Names the case in test listings instead of gtest's byte dump.
void PrintTo(const SharedCase& c, std::ostream* os) { *os << c.file; }

const SharedCase kCases[] = {
    {"naca0012_smooth_aoa0.json", 0, false, 0.357},
    {"naca0012_smooth_aoa30.json", 30, false, 0.44},  // the paper: 0.513, we reach ~0.442
    {"naca0012_aoa0.json", 0, true, 0.30},
    {"naca0012_aoa30.json", 30, true, 0.30},
};

class Naca0012SharedFiles : public ::testing::TestWithParam<SharedCase> {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kNaca / GetParam().file))
      GTEST_SKIP() << (kNaca / GetParam().file) << " not present";
  }
};

TEST_P(Naca0012SharedFiles, Aligns) {
  const SharedCase& c = GetParam();
  const Mesh grid = io::read_mesh((kNaca / "grid.msh").string()).mesh;
  ASSERT_EQ(grid.num_nodes(), 4316);
  ASSERT_EQ(grid.num_triangles(), 8364);
  const CurveDocument doc = io::read_curve_document((kNaca / c.file).string());
  ASSERT_EQ(doc.curves.size(), 1u);
  const Figures f = align_and_check(std::string("shared ") + c.file, grid, doc.curves);
  EXPECT_GE(f.min_quality, c.min_quality);
}

// The file holds the curve the demo builds in memory, so the two agree.
TEST_P(Naca0012SharedFiles, IsTheInMemoryCurve) {
  const SharedCase& c = GetParam();
  const CurveSpec file = io::read_curve_document((kNaca / c.file).string()).curves.at(0);
  const CurveSpec mem = naca0012_curve(c.aoa, c.sharp);
  EXPECT_EQ(file.closed, mem.closed);
  EXPECT_EQ(file.corners, mem.corners);
  EXPECT_EQ(file.prescribed, mem.prescribed);
  ASSERT_EQ(file.points.size(), mem.points.size());
  for (size_t i = 0; i < file.points.size(); ++i)
    EXPECT_LT((file.points[i] - mem.points[i]).norm(), 1e-12) << "point " << i;
}

INSTANTIATE_TEST_SUITE_P(Bench, Naca0012SharedFiles, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<SharedCase>& info) {
                           std::string n = info.param.file;
                           n = n.substr(0, n.find('.'));
                           return n;
                         });

}  // namespace
}  // namespace ralign::e2e
