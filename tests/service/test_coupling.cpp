// The coupling semantics of ralign.proto: windows, iterations, the committed
// base, and steps that fail leaving the session as it was.
#include "support.hpp"

namespace ralign::test {
namespace {

using CouplingTest = ServiceTest;

TEST_F(CouplingTest, DeltasReproduceTheServersPositions) {
  const Mesh mesh = grid_mesh(20);
  const std::string id = create_session(*stub_, mesh);
  std::vector<double> base = xyz_of(mesh), pending;
  for (int k = 0; k < 10; ++k) {
    v1::StepResult r;
    ASSERT_TRUE(aligned(*stub_, id, circle(0.45 + 0.01 * k, 0.5 + 0.005 * k), k, 0, &r))
        << "step " << k;
    if (!pending.empty()) base = pending;  // window k committed window k-1
    pending = apply_step(base, r);
    const v1::GetMeshResponse m = get_mesh(*stub_, id);
    EXPECT_LE(relative_difference(pending, to_vector(m.current_xyz())), 1e-12) << "step " << k;
    EXPECT_LE(relative_difference(base, to_vector(m.committed_xyz())), 1e-12) << "step " << k;
  }
}

TEST_F(CouplingTest, AFailedFrameLeavesTheSessionUnchanged) {
  const std::string id = create_session(*stub_, grid_mesh(20));
  v1::StepResult r;
  ASSERT_TRUE(align(*stub_, id, circle(0.5, 0.5), 0, 0, &r).ok());
  ASSERT_TRUE(align(*stub_, id, circle(0.51, 0.5), 1, 0, &r).ok());
  const v1::GetMeshResponse before = get_mesh(*stub_, id);
  const std::vector<CurveSpec> outside = circle(1.2, 0.5);  // leaves [0,1]^2

  // Same window and a new one, unary and streamed: refused, nothing changes.
  for (long window : {1L, 2L}) {
    const grpc::Status s = align(*stub_, id, outside, window, 1, &r);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << window;
    EXPECT_EQ(get_mesh(*stub_, id).SerializeAsString(), before.SerializeAsString()) << window;
  }
  {
    TrackStream track(*stub_);
    ASSERT_TRUE(track.step(frame(id, 2, outside), &r));
    EXPECT_EQ(r.status(), v1::StepResult::REJECTED);
    EXPECT_FALSE(r.message().empty());
    EXPECT_TRUE(track.finish().ok());
  }
  EXPECT_EQ(get_mesh(*stub_, id).SerializeAsString(), before.SerializeAsString());

  // The next good frame works, measured from the same base as before.
  ASSERT_TRUE(align(*stub_, id, circle(0.52, 0.5), 2, 0, &r, true).ok());
  EXPECT_EQ(r.status(), v1::StepResult::ALIGNED);
  EXPECT_LE(
      relative_difference(apply_step(to_vector(before.current_xyz()), r), to_vector(r.positions())),
      1e-12);
}

TEST_F(CouplingTest, IterationsOfAWindowShareTheirBase) {
  const Mesh mesh = grid_mesh(20);
  const auto c0 = circle(0.5, 0.5), c1a = circle(0.52, 0.5), c1b = circle(0.53, 0.51);
  const std::string a = create_session(*stub_, mesh);
  v1::StepResult r0, r1a, r1b;
  ASSERT_TRUE(aligned(*stub_, a, c0, 0, 0, &r0, true));
  ASSERT_TRUE(aligned(*stub_, a, c1a, 1, 0, &r1a, true));
  ASSERT_TRUE(aligned(*stub_, a, c1b, 1, 1, &r1b, true));
  EXPECT_EQ(r1b.iteration(), 1);

  // Both iterations are measured from window 0's result ...
  const std::vector<double> base = to_vector(r0.positions());
  EXPECT_LE(relative_difference(apply_step(base, r1a), to_vector(r1a.positions())), 1e-12);
  EXPECT_LE(relative_difference(apply_step(base, r1b), to_vector(r1b.positions())), 1e-12);
  v1::GetMeshResponse m = get_mesh(*stub_, a);
  EXPECT_EQ(to_vector(m.committed_xyz()), base);
  EXPECT_EQ(to_vector(m.current_xyz()), to_vector(r1b.positions()));

  // ... and iteration 1 starts from there, not from iteration 0: a session
  // that never saw c1a gets the very same result.
  const std::string b = create_session(*stub_, mesh);
  v1::StepResult s0, s1;
  ASSERT_TRUE(align(*stub_, b, c0, 0, 0, &s0, true).ok());
  ASSERT_TRUE(align(*stub_, b, c1b, 1, 0, &s1, true).ok());
  EXPECT_EQ(to_vector(s1.positions()), to_vector(r1b.positions()));

  // A new window commits the last aligned iteration of the previous one.
  v1::StepResult r2;
  ASSERT_TRUE(align(*stub_, a, circle(0.54, 0.51), 2, 0, &r2, true).ok());
  m = get_mesh(*stub_, a);
  EXPECT_EQ(to_vector(m.committed_xyz()), to_vector(r1b.positions()));
  EXPECT_EQ(m.window(), 2);
  EXPECT_LE(
      relative_difference(apply_step(to_vector(r1b.positions()), r2), to_vector(r2.positions())),
      1e-12);
}

TEST_F(CouplingTest, AnIncompleteStepReturnsPositionsAndChangesNothing) {
  const Mesh mesh = grid_mesh(10);
  const std::string id = create_session(*stub_, mesh);
  v1::StepResult good;
  ASSERT_TRUE(aligned(*stub_, id, line("a", 0.5), 0, 0, &good, true));
  const v1::GetMeshResponse before = get_mesh(*stub_, id);

  // Three curves 0.02 apart on a mesh of size 0.1: not all can be edges.
  std::vector<CurveSpec> crowded = line("a", 0.5);
  for (const char* c : {"b", "c"}) {
    crowded.push_back(line(c, 0.5 + 0.02 * crowded.size())[0]);
  }
  v1::StepResult r;
  ASSERT_TRUE(align(*stub_, id, crowded, 0, 1, &r, true).ok());
  if (r.status() == v1::StepResult::ALIGNED) GTEST_SKIP() << "the core aligned the crowded curves";
  ASSERT_EQ(r.status(), v1::StepResult::INCOMPLETE);
  EXPECT_FALSE(r.message().empty());
  EXPECT_EQ(r.report().quality_after().inverted(), 0);
  ASSERT_EQ(r.positions_size(), 3 * mesh.num_nodes());  // the valid mesh it reached
  EXPECT_LE(relative_difference(apply_step(to_vector(before.committed_xyz()), r),
                                to_vector(r.positions())),
            1e-12);
  EXPECT_EQ(get_mesh(*stub_, id).SerializeAsString(), before.SerializeAsString());

  // The next window commits the last ALIGNED iteration, not the incomplete
  // one (whatever becomes of its own step, which now starts from there).
  ASSERT_TRUE(align(*stub_, id, crowded, 1, 0, &r, true).ok());
  const v1::GetMeshResponse after = get_mesh(*stub_, id);
  EXPECT_EQ(to_vector(after.committed_xyz()), to_vector(good.positions()));
  EXPECT_EQ(after.window(), 1);
  EXPECT_EQ(after.has_pending(), r.status() == v1::StepResult::ALIGNED);
}

TEST_F(CouplingTest, WindowsMaySkipNumbers) {
  const std::string id = create_session(*stub_, grid_mesh(20));
  v1::StepResult r;
  ASSERT_TRUE(align(*stub_, id, circle(0.5, 0.5), 10, 0, &r, true).ok());
  const std::vector<double> p10 = to_vector(r.positions());
  ASSERT_TRUE(align(*stub_, id, circle(0.51, 0.5), 20, 0, &r).ok());
  EXPECT_EQ(to_vector(get_mesh(*stub_, id).committed_xyz()), p10);
}

TEST_F(CouplingTest, ExplicitCouplingThroughTrack) {
  const Mesh mesh = grid_mesh(20);
  const std::string id = create_session(*stub_, mesh);
  TrackStream track(*stub_);
  std::vector<double> mine = xyz_of(mesh);  // applied deltas, one window a frame
  for (int k = 0; k < 6; ++k) {
    v1::StepResult r;
    ASSERT_TRUE(track.step(frame(id, k, circle(0.45 + 0.02 * k, 0.5), k == 5), &r));
    ASSERT_EQ(r.status(), v1::StepResult::ALIGNED) << r.message();
    mine = apply_step(mine, r);
    if (k == 5) {
      EXPECT_LE(relative_difference(mine, to_vector(r.positions())), 1e-12);
    }
  }
  EXPECT_TRUE(track.finish().ok());
  EXPECT_LE(relative_difference(mine, to_vector(get_mesh(*stub_, id).current_xyz())), 1e-12);
}

}  // namespace
}  // namespace ralign::test
