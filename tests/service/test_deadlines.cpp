// Deadlines and cancellation: a step whose deadline passes, or whose stream
// is cancelled, stops at the next sweep and never becomes the pending or
// the committed state.
#include <thread>

#include "support.hpp"

namespace ralign::test {
namespace {

using namespace std::chrono_literals;

using DeadlineTest = ServiceTest;

// A mesh on which a cold alignment takes the server far longer than the
// deadlines below, so that no step can finish before them (see
// test_client.cpp's deadline test).
Mesh slow_mesh() { return grid_mesh(200); }

grpc::Status align_within(v1::AlignmentService::Stub& stub, const std::string& session,
                          const std::vector<CurveSpec>& curves, long window, int iteration,
                          bool converged, std::chrono::milliseconds deadline) {
  v1::AlignRequest request = align_request(session, curves, window, iteration);
  request.set_converged(converged);
  v1::StepResult result;
  return send(stub, request, &result, deadline);
}

TEST_F(DeadlineTest, AStepPastItsDeadlineChangesNothing) {
  const std::string id = create_session(*stub_, slow_mesh());
  v1::StepResult r;
  ASSERT_TRUE(aligned(*stub_, id, circle(0.5, 0.5), 0, 0, &r));  // window 0 has a pending iteration
  const v1::GetMeshResponse before = get_mesh(*stub_, id);
  ASSERT_TRUE(before.has_pending());

  // Another iteration of window 0 (a cold alignment: the window's base is
  // the reference mesh), a converged one, and a step opening window 1 (which
  // would first commit window 0's pending iteration).
  const struct {
    long window;
    int iteration;
    bool converged;
  } steps[] = {{0, 1, false}, {0, 2, true}, {1, 0, false}, {1, 0, true}};
  for (const auto& s : steps) {
    const grpc::Status status = align_within(*stub_, id, circle(0.35, 0.6, 0.2, 24, "other"),
                                             s.window, s.iteration, s.converged, 1ms);
    EXPECT_EQ(status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED)
        << s.window << "/" << s.iteration << ": " << status.error_message();
    EXPECT_EQ(get_mesh(*stub_, id).SerializeAsString(), before.SerializeAsString())
        << s.window << "/" << s.iteration;
  }
  // The session is free and where it was: window 1 commits window 0's iteration.
  ASSERT_TRUE(aligned(*stub_, id, circle(0.51, 0.5), 1, 0, &r));
  EXPECT_EQ(r.base_window(), 0);
  EXPECT_EQ(r.base_commit(), 1);
}

TEST_F(DeadlineTest, ACancelledStreamStepIsNotKept) {
  const std::string id = create_session(*stub_, slow_mesh());
  v1::GetMeshResponse before;
  {
    TrackStream track(*stub_);
    v1::StepResult r;
    ASSERT_TRUE(track.step(frame(id, 0, circle(0.5, 0.5)), &r));
    ASSERT_EQ(r.status(), v1::StepResult::ALIGNED);
    before = get_mesh(*stub_, id);
    // A cold iteration of window 0, cancelled while the server solves it.
    v1::Frame f = frame(id, 0, circle(0.35, 0.6, 0.2, 24, "other"));
    f.set_iteration(1);
    f.set_converged(true);
    ASSERT_TRUE(track->Write(f));
    track.context().TryCancel();
    EXPECT_EQ(track->Finish().error_code(), grpc::StatusCode::CANCELLED);
  }
  // The stream's lease goes with its step: a new stream attaches, and its
  // window 1 builds on window 0's first iteration, not the cancelled one.
  EXPECT_TRUE(attach_when_free(*stub_, id, 1).ok());
  const v1::GetMeshResponse after = get_mesh(*stub_, id);
  EXPECT_EQ(after.committed_window(), 0);
  EXPECT_EQ(after.commit(), 1);
  EXPECT_EQ(to_vector(get_mesh(*stub_, id).committed_xyz()), to_vector(before.current_xyz()));
}

}  // namespace
}  // namespace ralign::test
