// Keepalive and silent streams: a Track stream whose connection goes
// half-open ends (the server's pings go unanswered), and one that sends no
// frame for --stream-timeout is ended; either way the session is let go and
// can be reaped when idle.
#include <thread>

#include "support.hpp"

namespace ralign::test {
namespace {

using namespace std::chrono_literals;

class KeepaliveTest : public ServiceTest {
  std::vector<std::string> server_args() const override {
    return {"--keepalive-time", "1", "--keepalive-timeout", "1", "--idle-timeout", "2"};
  }
};

TEST_F(KeepaliveTest, AHalfOpenStreamEndsAndItsSessionIsReaped) {
  const std::string id = create_session(*stub_, grid_mesh(10));
  TcpRelay relay(server_->port());
  auto far = make_stub(relay.address());
  TrackStream track(*far);
  v1::StepResult r;
  ASSERT_TRUE(track.step(frame(id, 0, circle(0.5, 0.5)), &r));
  ASSERT_EQ(r.status(), v1::StepResult::ALIGNED);
  ASSERT_EQ(attach_stream(*stub_, id, 1).error_code(), grpc::StatusCode::FAILED_PRECONDITION);

  // The network drops everything from now on, and neither end is told.
  relay.freeze();
  // The server's next pings go unanswered; it closes the connection, which
  // ends the stream and frees the session for another stream ...
  const grpc::Status s = attach_when_free(*stub_, id, 1);
  EXPECT_TRUE(s.ok()) << s.error_code() << ": " << s.error_message();
  // ... and, once it is left alone, to be reaped as idle.
  std::this_thread::sleep_for(3500ms);
  EXPECT_EQ(get_mesh_status(*stub_, id).error_code(), grpc::StatusCode::NOT_FOUND);
  track.context().TryCancel();
  track->Finish();
}

class StreamTimeoutTest : public ServiceTest {
  std::vector<std::string> server_args() const override { return {"--stream-timeout", "1"}; }
};

TEST_F(StreamTimeoutTest, AStreamSilentTooLongIsEnded) {
  const std::string id = create_session(*stub_, grid_mesh(10));
  {  // Frames every 300 ms: never silent for a second.
    TrackStream track(*stub_);
    for (long w = 0; w < 8; ++w) {
      v1::StepResult r;
      ASSERT_TRUE(track.step(frame(id, w, circle(0.45 + 0.01 * w, 0.5)), &r)) << w;
      EXPECT_EQ(r.status(), v1::StepResult::ALIGNED);
      std::this_thread::sleep_for(300ms);
    }
    EXPECT_TRUE(track.finish().ok());
  }
  TrackStream track(*stub_);
  v1::StepResult r;
  ASSERT_TRUE(track.step(frame(id, 8, circle(0.5, 0.5)), &r));
  // Then nothing: the server ends the stream (its Read returns, cancelled).
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(track->Read(&r));
  EXPECT_EQ(track->Finish().error_code(), grpc::StatusCode::CANCELLED);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 30s);
  EXPECT_TRUE(attach_when_free(*stub_, id, 9).ok());  // the session is let go
}

}  // namespace
}  // namespace ralign::test
