// Aligner::advance runs a warm step the policy keeps as it is in place on
// the committed state (single_solve.hpp's advance_in_place). Its result
// must be solve(Warm) + commit's bit for bit, step after step: the steps
// kept in place, the ones that fall back to a cold alignment, and the ones
// that are not aligned. Streams on a plane and on a surface, with pins and
// corners, a curve leaving a wall and the Turek-Hron flag on its cylinder.
// A cancelled step leaves the committed state as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "e2e_support.hpp"
#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/io/mesh_io.hpp"

namespace ralign::e2e {
namespace {

using Frames = std::vector<std::vector<CurveSpec>>;

void expect_same_state(const AlignmentState& a, const AlignmentState& b, const std::string& at) {
  ASSERT_EQ(a.positions.size(), b.positions.size()) << at;
  int positions = 0, roles = 0, places = 0, qualities = 0;
  for (size_t v = 0; v < a.positions.size(); ++v) {
    positions += a.positions[v] != b.positions[v];
    roles += a.role[v] != b.role[v];
    const CurvePlace &p = a.place[v], &q = b.place[v];
    if (is_curve_role(a.role[v]))
      places += p.curve != q.curve || p.segment != q.segment || p.t != q.t || p.pin != q.pin;
  }
  ASSERT_EQ(a.triangle_quality.size(), b.triangle_quality.size()) << at;
  for (size_t f = 0; f < a.triangle_quality.size(); ++f)
    qualities += a.triangle_quality[f] != b.triangle_quality[f];
  EXPECT_EQ(positions, 0) << at;
  EXPECT_EQ(roles, 0) << at;
  EXPECT_EQ(places, 0) << at;
  EXPECT_EQ(qualities, 0) << at;
  EXPECT_EQ(a.extra_places.size(), b.extra_places.size()) << at;
  EXPECT_EQ(a.aligned, b.aligned) << at;
  EXPECT_EQ(a.quality.min, b.quality.min) << at;
  EXPECT_EQ(a.quality.mean, b.quality.mean) << at;
  EXPECT_EQ(a.quality.histogram, b.quality.histogram) << at;
  EXPECT_EQ(a.curves.size(), b.curves.size()) << at;
}

void expect_same_report(const AlignReport& a, const AlignReport& b, const std::string& at) {
  EXPECT_EQ(a.status, b.status) << at;
  EXPECT_EQ(a.fell_back_to_cold, b.fell_back_to_cold) << at;
  EXPECT_EQ(a.iterations, b.iterations) << at;
  EXPECT_EQ(a.nodes_moved, b.nodes_moved) << at;
  EXPECT_EQ(a.quality_after.min, b.quality_after.min) << at;
  EXPECT_EQ(a.quality_after.mean, b.quality_after.mean) << at;
  EXPECT_EQ(a.quality_after.inverted, b.quality_after.inverted) << at;
  EXPECT_EQ(a.quality_before.min, b.quality_before.min) << at;
  EXPECT_EQ(a.largest_node_move, b.largest_node_move) << at;
  EXPECT_EQ(a.largest_curve_move, b.largest_curve_move) << at;
  EXPECT_EQ(a.warnings.size(), b.warnings.size()) << at;
  ASSERT_EQ(a.curves.size(), b.curves.size()) << at;
  for (size_t c = 0; c < a.curves.size(); ++c)
    EXPECT_EQ(a.curves[c].coverage, b.curves[c].coverage) << at;
}

// Returns how many warm steps aligned (so a stream that never gets there
// does not pass by saying nothing).
int compare_stream(const std::string& name, const Mesh& mesh, const Frames& frames,
                   AlignOptions options = {}) {
  Aligner in_place(mesh, options), copied(mesh, options);
  int aligned = 0;
  for (size_t k = 0; k < frames.size(); ++k) {
    const std::string at = name + ", step " + std::to_string(k);
    const Start start = k == 0 ? Start::Cold : Start::Warm;
    const AlignReport a = k == 0 ? in_place.align(frames[k]) : in_place.advance(frames[k]);
    Alignment b = copied.solve(frames[k], start);
    if (b.report.status == AlignStatus::Aligned) copied.commit(std::move(b.state));
    expect_same_report(a, b.report, at);
    expect_same_state(in_place.state(), copied.state(), at);
    aligned += k > 0 && a.status == AlignStatus::Aligned;
  }
  return aligned;
}

CurveSpec moved(CurveSpec c, const Vec2& by) {
  for (Vec2& p : c.points) p += by;
  return c;
}

TEST(InPlaceSteps, PitchingProfileWithItsFallBacks) {
  Frames frames;
  for (int s = 0; s <= 60; ++s) frames.push_back({naca0012_curve(s <= 30 ? s : 60 - s, true)});
  EXPECT_EQ(compare_stream("pitching", naca0012_grid(), frames), 60);
}

TEST(InPlaceSteps, SmallCircleOnALargeGrid) {
  Frames frames;
  for (int s = 0; s <= 12; ++s) frames.push_back({circle("c", {0.4 + 0.002 * s, 0.5}, 0.05, 24)});
  EXPECT_EQ(compare_stream("small circle", triangulated_grid(200, 200, 0, 1, 0, 1), frames), 12);
}

TEST(InPlaceSteps, StarWithCornersAndAFastCircle) {
  Frames frames;
  for (int s = 0; s <= 10; ++s) {
    CurveSpec star;
    star.id = "star";
    star.closed = true;
    for (int i = 0; i < 10; ++i) {
      const double a = M_PI / 2 + M_PI * i / 5 + 0.03 * s;
      star.points.push_back(Vec2(0.35, 0.5) +
                            (i % 2 == 0 ? 0.2 : 0.09) * Vec2(std::cos(a), std::sin(a)));
      star.corners.push_back(i);
    }
    frames.push_back({star, circle("fast", {0.72, 0.3 + 0.03 * s}, 0.1, 20)});
  }
  AlignOptions sliding;
  sliding.slide_boundary = true;
  EXPECT_GT(
      compare_stream("star and circle", triangulated_grid(50, 50, 0, 1, 0, 1), frames, sliding), 0);
}

// The global phase moves every node: the step's qualities are found afresh,
// still in place.
TEST(InPlaceSteps, GlobalSmoothingMovesTheWholeMesh) {
  Frames frames;
  for (int s = 0; s <= 5; ++s) frames.push_back({circle("c", {0.45 + 0.01 * s, 0.5}, 0.2, 24)});
  AlignOptions global;
  global.smoothing = Smoothing::Global;
  EXPECT_EQ(compare_stream("global", triangulated_grid(30, 30, 0, 1, 0, 1), frames, global), 5);
}

TEST(InPlaceSteps, MovingContourOnATerrain) {
  Frames frames;
  for (int s = 0; s <= 6; ++s) frames.push_back({moved(terrain_curves()[0], {0.01 * s, 0.0})});
  EXPECT_EQ(compare_stream("terrain", terrain_mesh(40), frames), 6);
}

TEST(InPlaceSteps, TurekHronFlagOnItsCylinder) {
  const Mesh mesh =
      io::read_mesh(std::string(RALIGN_SOURCE_DIR) + "/examples/meshes/turek_hron.msh").mesh;
  Frames frames;
  for (int s = 0; s <= 12; ++s) frames.push_back({turek_hron_flag(turek_hron_deflection(s))});
  EXPECT_EQ(compare_stream("turek-hron", mesh, frames), 12);
}

// The curve's stretch along the bottom wall shrinks step by step: the
// boundary nodes it leaves lose their wall role without moving, a change
// the touched-node log does not see (the in-place step looks for it).
TEST(InPlaceSteps, ACurveLeavingAWall) {
  Frames frames;
  for (int s = 0; s <= 6; ++s) {
    CurveSpec c = open_curve(
        "hug",
        {{0.2 + 0.02 * s, 0.0}, {0.35, 0.0}, {0.5, 0.0}, {0.62, 0.09}, {0.72, 0.25}, {0.8, 0.42}});
    c.corners = {2};
    frames.push_back({c});
  }
  EXPECT_GT(compare_stream("leaving a wall", jittered_grid(30, 30, 0.25, 12u), frames), 0);
}

TEST(InPlaceSteps, ACancelledStepLeavesTheCommittedStateAsItWas) {
  Aligner aligner(triangulated_grid(60, 60, 0, 1, 0, 1));
  ASSERT_EQ(aligner.align({circle("c", {0.5, 0.5}, 0.2, 24)}).status, AlignStatus::Aligned);
  const AlignmentState before = aligner.state();
  int polls = 0;
  const StopCheck stop = [&] { return ++polls > 3; };  // inside the step's sweeps
  EXPECT_THROW(aligner.advance({circle("c", {0.53, 0.5}, 0.2, 24)}, stop), Cancelled);
  EXPECT_GT(polls, 3);
  expect_same_state(aligner.state(), before, "after the cancelled step");
  // The next step starts from there, as a fresh aligner from that state would.
  Aligner fresh(triangulated_grid(60, 60, 0, 1, 0, 1));
  fresh.commit(before);
  const AlignReport a = aligner.advance({circle("c", {0.51, 0.5}, 0.2, 24)});
  const AlignReport b = fresh.advance({circle("c", {0.51, 0.5}, 0.2, 24)});
  expect_same_report(a, b, "the step after");
  expect_same_state(aligner.state(), fresh.state(), "the step after");
}

}  // namespace
}  // namespace ralign::e2e
