// Exact commit (ralign.proto's table of transitions): a converged iteration
// is committed at once, ALIGNED or INCOMPLETE; every result names its base;
// a step expecting another base is refused and changes nothing.
#include "support.hpp"

namespace ralign::test {
namespace {

using CommitTest = ServiceTest;

grpc::Status step(v1::AlignmentService::Stub& stub, const std::string& session,
                  const std::vector<CurveSpec>& curves, long window, int iteration, bool converged,
                  v1::StepResult* result, std::optional<long> expect = std::nullopt) {
  v1::AlignRequest request = align_request(session, curves, window, iteration);
  request.set_converged(converged);
  request.set_include_positions(true);
  if (expect) request.set_expect_base_commit(*expect);
  return send(stub, request, result);
}

TEST_F(CommitTest, AConvergedIterationIsCommittedAtOnceAndClosesItsWindow) {
  const Mesh mesh = grid_mesh(20);
  const std::string id = create_session(*stub_, mesh);
  v1::StepResult r0, r1;
  ASSERT_TRUE(step(*stub_, id, circle(0.5, 0.5), 0, 0, false, &r0).ok());
  ASSERT_TRUE(step(*stub_, id, circle(0.51, 0.5), 0, 1, true, &r1).ok());
  ASSERT_EQ(r1.status(), v1::StepResult::ALIGNED);
  EXPECT_TRUE(r1.committed());
  EXPECT_EQ(r1.base_window(), -1);  // both iterations start from the reference
  EXPECT_EQ(r1.base_commit(), 0);
  EXPECT_EQ(r1.commit(), 1);
  EXPECT_FALSE(r0.committed());
  EXPECT_EQ(r0.commit(), 0);

  v1::GetMeshResponse m = get_mesh(*stub_, id);
  EXPECT_EQ(to_vector(m.committed_xyz()), to_vector(r1.positions()));
  EXPECT_EQ(to_vector(m.current_xyz()), to_vector(r1.positions()));
  EXPECT_FALSE(m.has_pending());
  EXPECT_TRUE(m.window_closed());
  EXPECT_EQ(m.window(), 0);
  EXPECT_EQ(m.committed_window(), 0);
  EXPECT_EQ(m.commit(), 1);

  // The window takes no more iterations, converged or not ...
  v1::StepResult r;
  for (bool converged : {false, true}) {
    const grpc::Status s = step(*stub_, id, circle(0.52, 0.5), 0, 2, converged, &r);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_NE(s.error_message().find("converged"), std::string::npos) << s.error_message();
  }
  EXPECT_EQ(get_mesh(*stub_, id).SerializeAsString(), m.SerializeAsString());
  // ... and the next window builds on the converged iteration.
  ASSERT_TRUE(step(*stub_, id, circle(0.52, 0.5), 1, 0, false, &r).ok());
  EXPECT_EQ(r.base_window(), 0);
  EXPECT_EQ(r.base_commit(), 1);
  EXPECT_EQ(apply_step(to_vector(r1.positions()), r), to_vector(r.positions()));
}

TEST_F(CommitTest, AConvergedIncompleteIterationIsCommittedToo) {
  const std::string id = create_session(*stub_, grid_mesh(10));
  v1::StepResult good, r;
  ASSERT_TRUE(step(*stub_, id, line("a", 0.5), 0, 0, false, &good).ok());
  ASSERT_EQ(good.status(), v1::StepResult::ALIGNED);
  // Three curves 0.02 apart on a mesh of size 0.1: not all can be edges.
  std::vector<CurveSpec> crowded = line("a", 0.5);
  for (const char* c : {"b", "c"}) crowded.push_back(line(c, 0.5 + 0.02 * crowded.size())[0]);
  ASSERT_TRUE(step(*stub_, id, crowded, 0, 1, true, &r).ok());
  ASSERT_EQ(r.status(), v1::StepResult::INCOMPLETE);
  EXPECT_TRUE(r.committed());
  EXPECT_EQ(r.commit(), 1);
  const v1::GetMeshResponse m = get_mesh(*stub_, id);
  EXPECT_EQ(to_vector(m.committed_xyz()), to_vector(r.positions()));  // what the solver used
  EXPECT_EQ(m.committed_window(), 0);
  EXPECT_FALSE(m.has_pending());  // not the earlier ALIGNED iteration
  // Without converged the same step commits nothing (the current rule) and
  // the next window builds on the ALIGNED iteration.
  const std::string other = create_session(*stub_, grid_mesh(10));
  ASSERT_TRUE(step(*stub_, other, line("a", 0.5), 0, 0, false, &good).ok());
  ASSERT_TRUE(step(*stub_, other, crowded, 0, 1, false, &r).ok());
  EXPECT_FALSE(r.committed());
  EXPECT_EQ(r.commit(), 0);
  ASSERT_TRUE(step(*stub_, other, line("a", 0.5), 1, 0, false, &r).ok());
  EXPECT_EQ(to_vector(get_mesh(*stub_, other).committed_xyz()), to_vector(good.positions()));
}

TEST_F(CommitTest, EveryResultNamesItsBase) {
  const std::string id = create_session(*stub_, grid_mesh(20));
  v1::StepResult r;
  // (window, iteration) -> (base window, base commit, commit after)
  const struct {
    long window;
    int iteration;
    std::vector<CurveSpec> curves;
    long base_window, base_commit, commit;
  } steps[] = {
      {0, 0, circle(0.5, 0.5), -1, 0, 0},   // window 0 opens on the reference
      {0, 1, circle(0.51, 0.5), -1, 0, 0},  // an iteration: same base
      {1, 0, circle(0.52, 0.5), 0, 1, 1},   // window 1 commits window 0's pending iteration
      {2, 0, circle(1.5, 0.5), 1, 2, 2},    // refused curves: nothing at all (below)
      {3, 0, circle(0.53, 0.5), 1, 2, 2},   // window 3 commits window 1's
  };
  for (const auto& s : steps) {
    const grpc::Status status = step(*stub_, id, s.curves, s.window, s.iteration, false, &r);
    if (s.window == 2) {
      EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
      continue;
    }
    ASSERT_TRUE(status.ok()) << status.error_message();
    EXPECT_EQ(r.base_window(), s.base_window) << s.window << "/" << s.iteration;
    EXPECT_EQ(r.base_commit(), s.base_commit) << s.window << "/" << s.iteration;
    EXPECT_EQ(r.commit(), s.commit) << s.window << "/" << s.iteration;
    EXPECT_EQ(r.session_window(), s.window);
  }
  ASSERT_TRUE(reset_session(*stub_, id).ok());
  const v1::GetMeshResponse m = get_mesh(*stub_, id);
  EXPECT_EQ(m.commit(), 3);  // a reset is a commit: back to the reference
  EXPECT_EQ(m.committed_window(), -1);
  EXPECT_FALSE(m.has_window());
}

TEST_F(CommitTest, AStepExpectingAnotherBaseIsRefusedAndChangesNothing) {
  const std::string id = create_session(*stub_, grid_mesh(20));
  v1::StepResult r;
  ASSERT_TRUE(step(*stub_, id, circle(0.5, 0.5), 0, 0, false, &r, 0).ok());
  const v1::GetMeshResponse before = get_mesh(*stub_, id);
  // Window 1 would start from commit 1 (window 0's pending iteration committed).
  const grpc::Status s = step(*stub_, id, circle(0.51, 0.5), 1, 0, false, &r, 0);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::ABORTED);
  EXPECT_NE(s.error_message().find("commit 1"), std::string::npos) << s.error_message();
  EXPECT_EQ(get_mesh(*stub_, id).SerializeAsString(), before.SerializeAsString());
  {
    TrackStream track(*stub_);
    v1::Frame f = frame(id, 1, circle(0.51, 0.5));
    f.set_expect_base_commit(7);
    ASSERT_TRUE(track.step(f, &r));
    EXPECT_EQ(r.status(), v1::StepResult::REJECTED);
    EXPECT_EQ(r.base_commit(), 0);
    EXPECT_TRUE(track.finish().ok());
  }
  EXPECT_EQ(get_mesh(*stub_, id).SerializeAsString(), before.SerializeAsString());
  ASSERT_TRUE(step(*stub_, id, circle(0.51, 0.5), 1, 0, false, &r, 1).ok());
  EXPECT_EQ(r.base_commit(), 1);
}

}  // namespace
}  // namespace ralign::test
