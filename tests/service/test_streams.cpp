// Track streams under concurrency, cancellation and server shutdown.
#include <thread>

#include "support.hpp"

namespace ralign::test {
namespace {

using namespace std::chrono_literals;

// The frames here move a circle along x, and want the positions back.
v1::Frame circle_frame(const std::string& session, long window, double cx) {
  return frame(session, window, circle(cx, 0.5), true);
}

using StreamTest = ServiceTest;

TEST_F(StreamTest, TwoClientsStreamToTwoSessionsAtOnce) {
  const Mesh mesh = grid_mesh(20);
  constexpr int kFrames = 8;
  std::vector<std::vector<double>> last(2);
  std::vector<int> aligned(2, 0);
  std::vector<std::thread> threads;
  for (int c = 0; c < 2; ++c) {
    threads.emplace_back([&, c] {
      auto stub = make_stub(server_->address());  // a channel of its own
      const std::string id = create_session(*stub, mesh);
      TrackStream track(*stub);
      for (int k = 0; k < kFrames; ++k) {
        // The two clients move their circles in opposite directions.
        v1::StepResult r;
        if (!track.step(circle_frame(id, k, 0.5 + (c == 0 ? 1 : -1) * 0.01 * k), &r)) break;
        aligned[c] += r.status() == v1::StepResult::ALIGNED;
        last[c] = to_vector(r.positions());
      }
      EXPECT_TRUE(track.finish().ok());
      EXPECT_EQ(to_vector(get_mesh(*stub, id).current_xyz()), last[c]);
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(aligned[0], kFrames);
  EXPECT_EQ(aligned[1], kFrames);
  EXPECT_NE(last[0], last[1]);
}

TEST_F(StreamTest, ClientCancelsMidStreamAndTheSessionStaysUsable) {
  const std::string id = create_session(*stub_, grid_mesh(20));
  {
    TrackStream track(*stub_);
    v1::StepResult r;
    ASSERT_TRUE(track.step(circle_frame(id, 0, 0.5), &r));
    track->Write(circle_frame(id, 1, 0.51));  // in flight when we cancel
    track.context().TryCancel();
    EXPECT_EQ(track->Finish().error_code(), grpc::StatusCode::CANCELLED);
  }
  // A unary step works at once; a new stream once the server noticed the
  // cancellation and let go of the session.
  v1::StepResult r;
  ASSERT_TRUE(align(*stub_, id, circle(0.52, 0.5), 2, 0, &r).ok());
  EXPECT_EQ(r.status(), v1::StepResult::ALIGNED);
  grpc::Status last;
  for (int attempt = 0; attempt < 50; ++attempt) {
    TrackStream track(*stub_);
    track->Write(circle_frame(id, 3, 0.53));
    track->WritesDone();
    v1::StepResult got;
    const bool read = track->Read(&got);
    last = track->Finish();
    if (last.error_code() == grpc::StatusCode::FAILED_PRECONDITION) {
      std::this_thread::sleep_for(100ms);
      continue;
    }
    EXPECT_TRUE(read);
    EXPECT_EQ(got.status(), v1::StepResult::ALIGNED);
    break;
  }
  EXPECT_TRUE(last.ok()) << last.error_message();
}

// Everything at once, for the ThreadSanitizer build (scripts/test, stage
// tsan) as much as for the result: clients on channels of their own
// streaming, stepping, reading, resetting and closing their sessions while
// the reaper closes idle ones, a session closed by another client in the
// middle of its stream, then SIGTERM with streams still open.
class BusyServerTest : public ServiceTest {
  std::vector<std::string> server_args() const override {
    return {"--idle-timeout", "1", "--shutdown-grace", "2"};
  }
};

TEST_F(BusyServerTest, ClientsTheReaperACloseMidStreamAndShutdownAtOnce) {
  const Mesh mesh = grid_mesh(12);
  // 12 frames 150 ms apart: the reaper (every 250 ms, 1 s idle timeout)
  // closes the idle sessions while the clients stream.
  constexpr int kClients = 4, kFrames = 12;
  std::vector<int> steps_aligned(kClients, 0);
  std::vector<std::thread> threads;
  for (int c = 0; c < kClients; ++c) {
    threads.emplace_back([&, c] {
      auto stub = make_stub(server_->address());
      const std::string id = create_session(*stub, mesh);
      {
        TrackStream track(*stub);
        for (int k = 0; k < kFrames; ++k) {
          v1::StepResult r;
          if (!track.step(circle_frame(id, k, 0.5 + 0.003 * (c + 1) * k), &r)) break;
          steps_aligned[c] += r.status() == v1::StepResult::ALIGNED;
          std::this_thread::sleep_for(150ms);
        }
        EXPECT_TRUE(track.finish().ok());
      }
      v1::StepResult r;
      EXPECT_TRUE(aligned(*stub, id, circle(0.45, 0.5), kFrames, 0, &r));
      EXPECT_EQ(get_mesh(*stub, id).current_xyz_size(), 3 * mesh.num_nodes());
      EXPECT_TRUE(reset_session(*stub, id).ok());
      EXPECT_TRUE(close_session(*stub, id).ok());
    });
  }
  std::vector<std::string> idle;  // sessions left for the reaper
  for (int k = 0; k < 3; ++k) idle.push_back(create_session(*stub_, grid_mesh(4)));
  {  // a session closed by another client while its stream is open
    const std::string id = create_session(*stub_, mesh);
    TrackStream track(*stub_);
    v1::StepResult r;
    ASSERT_TRUE(track.step(circle_frame(id, 0, 0.5), &r));
    EXPECT_TRUE(close_session(*make_stub(server_->address()), id).ok());
    track->Write(circle_frame(id, 1, 0.51));
    while (track->Read(&r)) {
    }
    EXPECT_EQ(track.finish().error_code(), grpc::StatusCode::NOT_FOUND);
  }
  for (auto& t : threads) t.join();
  for (int c = 0; c < kClients; ++c) EXPECT_EQ(steps_aligned[c], kFrames) << "client " << c;
  for (const std::string& id : idle)
    EXPECT_EQ(get_mesh_status(*stub_, id).error_code(), grpc::StatusCode::NOT_FOUND);

  // SIGTERM with two streams open between frames: both end, the server exits 0.
  std::vector<std::unique_ptr<TrackStream>> open;
  for (int c = 0; c < 2; ++c) {
    const std::string id = create_session(*stub_, mesh);
    open.push_back(std::make_unique<TrackStream>(*stub_));
    v1::StepResult r;
    ASSERT_TRUE(open.back()->step(circle_frame(id, 0, 0.5), &r));
  }
  EXPECT_EQ(server_->terminate(), 0);
  for (auto& track : open) {
    v1::StepResult r;
    while ((*track)->Read(&r)) {
    }
    EXPECT_FALSE((*track)->Finish().ok());
  }
}

class ShutdownTest : public ServiceTest {
  std::vector<std::string> server_args() const override { return {"--shutdown-grace", "1"}; }
};

TEST_F(ShutdownTest, SigtermDuringAStreamEndsItCleanlyAndExitsZero) {
  const std::string id = create_session(*stub_, grid_mesh(20));
  TrackStream track(*stub_);
  v1::StepResult r;
  ASSERT_TRUE(track.step(circle_frame(id, 0, 0.5), &r));

  const auto t0 = std::chrono::steady_clock::now();
  std::thread stop([&] { EXPECT_EQ(server_->terminate(), 0); });
  // The stream ends without a reply; the status says the server went away.
  while (track->Read(&r)) {
  }
  const grpc::Status s = track->Finish();
  stop.join();
  EXPECT_TRUE(s.error_code() == grpc::StatusCode::UNAVAILABLE ||
              s.error_code() == grpc::StatusCode::CANCELLED)
      << s.error_code() << ": " << s.error_message();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 15s);
  EXPECT_FALSE(server_->running());
}

TEST_F(ShutdownTest, SigtermWithNothingInFlightExitsZero) {
  create_session(*stub_, grid_mesh(4));
  EXPECT_EQ(server_->terminate(), 0);
}

}  // namespace
}  // namespace ralign::test
