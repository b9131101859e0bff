// Sessions outlive the server: kill -9 (or SIGTERM) and a restart over the
// same --state-dir bring every session back, its committed state bit for
// bit, and a stream resumed at the next window gives the results a run
// without the crash gives.
#include <algorithm>
#include <cstring>
#include <map>
#include <thread>

#include "support.hpp"

namespace ralign::test {
namespace {

using namespace std::chrono_literals;

// A server over a state directory of the test's own, restarted at will.
class PersistenceTest : public ::testing::Test {
 protected:
  void SetUp() override { start(); }
  void TearDown() override {
    if (server_ && server_->running()) {
      EXPECT_EQ(server_->terminate(), 0);
    }
  }
  virtual std::vector<std::string> extra_args() const { return {}; }
  void start() {
    std::vector<std::string> args = {"--state-dir", state_.path()};
    const auto extra = extra_args();
    args.insert(args.end(), extra.begin(), extra.end());
    server_ = std::make_unique<ServerProcess>(args);
    stub_ = make_stub(server_->address());
  }
  void kill_and_restart() {
    server_->kill_hard();
    start();
  }

  TempDir state_;
  std::unique_ptr<ServerProcess> server_;
  std::unique_ptr<v1::AlignmentService::Stub> stub_;
};

// The frames of a circle moving along x; converged ones commit at once.
v1::Frame moving(const std::string& session, long window, bool converged) {
  v1::Frame f = frame(session, window, circle(0.40 + 0.012 * window, 0.5), true);
  f.set_converged(converged);
  return f;
}

grpc::Status align_converged(v1::AlignmentService::Stub& stub, const std::string& session,
                             long window, v1::StepResult* result) {
  v1::AlignRequest request = align_request(session, circle(0.40 + 0.012 * window, 0.5), window, 0);
  request.set_converged(true);
  request.set_include_positions(true);
  return send(stub, request, result);
}

// What survives a restart: everything of GetMesh but the pending iteration.
void expect_restored(const v1::GetMeshResponse& before, const v1::GetMeshResponse& after,
                     const std::string& what) {
  // Compared as bytes: bit for bit, -0.0 and NaN included.
  EXPECT_EQ(after.committed_xyz().size(), before.committed_xyz().size()) << what;
  EXPECT_EQ(std::memcmp(
                after.committed_xyz().data(), before.committed_xyz().data(),
                sizeof(double) * std::min(after.committed_xyz_size(), before.committed_xyz_size())),
            0)
      << what;
  EXPECT_EQ(to_vector(after.reference_xyz()), to_vector(before.reference_xyz())) << what;
  EXPECT_EQ(std::vector<int>(after.triangles().begin(), after.triangles().end()),
            std::vector<int>(before.triangles().begin(), before.triangles().end()))
      << what;
  EXPECT_EQ(after.has_window(), before.has_window()) << what;
  EXPECT_EQ(after.window(), before.window()) << what;
  EXPECT_EQ(after.window_closed(), before.window_closed()) << what;
  EXPECT_EQ(after.committed_window(), before.committed_window()) << what;
  EXPECT_EQ(after.commit(), before.commit()) << what;
  EXPECT_FALSE(after.has_pending()) << what << ": the pending iteration is not kept";
  EXPECT_EQ(to_vector(after.current_xyz()), to_vector(after.committed_xyz())) << what;
}

TEST_F(PersistenceTest, KillNineBringsEverySessionBackBitForBit) {
  // Sessions in every state: converged steps, a pending iteration, none at
  // all, a reset, and one closed.
  const std::string converged = create_session(*stub_, grid_mesh(20));
  const std::string pending = create_session(*stub_, grid_mesh(16));
  const std::string fresh = create_session(*stub_, grid_mesh(8));
  const std::string reset = create_session(*stub_, grid_mesh(12));
  const std::string closed = create_session(*stub_, grid_mesh(10));
  v1::StepResult r;
  for (long w = 0; w < 3; ++w) ASSERT_TRUE(align_converged(*stub_, converged, w, &r).ok());
  ASSERT_TRUE(aligned(*stub_, pending, circle(0.5, 0.5), 0, 0, &r));
  ASSERT_TRUE(aligned(*stub_, pending, circle(0.51, 0.5), 1, 0, &r));
  ASSERT_TRUE(aligned(*stub_, reset, circle(0.5, 0.5), 0, 0, &r));
  ASSERT_TRUE(aligned(*stub_, reset, circle(0.51, 0.5), 1, 0, &r));
  ASSERT_TRUE(reset_session(*stub_, reset).ok());
  ASSERT_TRUE(close_session(*stub_, closed).ok());
  std::map<std::string, v1::GetMeshResponse> before;
  for (const std::string& id : {converged, pending, fresh, reset})
    before[id] = get_mesh(*stub_, id);
  EXPECT_EQ(before[converged].commit(), 3);
  EXPECT_TRUE(before[pending].has_pending());
  EXPECT_EQ(before[reset].commit(), 2);

  kill_and_restart();
  for (const auto& [id, mesh] : before) expect_restored(mesh, get_mesh(*stub_, id), id);
  EXPECT_EQ(get_mesh_status(*stub_, closed).error_code(), grpc::StatusCode::NOT_FOUND);

  // Restored sessions step on; the reset one starts from the reference.
  ASSERT_TRUE(aligned(*stub_, pending, circle(0.52, 0.5), 2, 0, &r));
  EXPECT_EQ(r.base_window(), 0);  // window 1's pending iteration was lost with the server
  EXPECT_EQ(r.base_commit(), 1);
  ASSERT_TRUE(aligned(*stub_, reset, circle(0.5, 0.5), 0, 0, &r));
  EXPECT_EQ(r.base_window(), -1);
}

TEST_F(PersistenceTest, AKilledStreamResumesAtTheNextWindowWithTheSameResults) {
  constexpr long kWindows = 12, kKillAfter = 5;
  const Mesh mesh = grid_mesh(24);

  // The run without a crash, on a server of its own.
  std::vector<v1::StepResult> expected(kWindows);
  {
    ServerProcess other;
    auto stub = make_stub(other.address());
    const std::string id = create_session(*stub, mesh);
    TrackStream track(*stub);
    for (long w = 0; w < kWindows; ++w) {
      ASSERT_TRUE(track.step(moving(id, w, true), &expected[w]));
      ASSERT_EQ(expected[w].status(), v1::StepResult::ALIGNED) << w;
    }
    EXPECT_TRUE(track.finish().ok());
  }

  const std::string id = create_session(*stub_, mesh);
  const std::string bystander = create_session(*stub_, grid_mesh(10));
  {
    TrackStream track(*stub_);
    for (long w = 0; w <= kKillAfter; ++w) {
      v1::StepResult r;
      ASSERT_TRUE(track.step(moving(id, w, true), &r));
      EXPECT_EQ(to_vector(r.positions()), to_vector(expected[w].positions())) << w;
    }
    // The next frame is on its way when the server dies.
    track->Write(moving(id, kKillAfter + 1, true));
    server_->kill_hard();
    v1::StepResult ignored;
    while (track->Read(&ignored)) {
    }
    EXPECT_FALSE(track->Finish().ok());
  }
  start();

  // Back with its last committed window: kKillAfter, or the frame in flight
  // if the server committed it before it died; bit for bit either way.
  const v1::GetMeshResponse restored = get_mesh(*stub_, id);
  ASSERT_TRUE(restored.window_closed());
  const long last = restored.window();
  ASSERT_TRUE(last == kKillAfter || last == kKillAfter + 1) << last;
  EXPECT_EQ(to_vector(restored.committed_xyz()), to_vector(expected[last].positions()));
  EXPECT_EQ(restored.commit(), expected[last].commit());
  EXPECT_FALSE(get_mesh(*stub_, bystander).has_window());

  TrackStream track(*stub_);
  for (long w = last + 1; w < kWindows; ++w) {
    v1::StepResult r;
    ASSERT_TRUE(track.step(moving(id, w, true), &r));
    ASSERT_EQ(r.status(), v1::StepResult::ALIGNED) << w << ": " << r.message();
    EXPECT_EQ(to_vector(r.positions()), to_vector(expected[w].positions())) << w;
    EXPECT_EQ(std::vector<int>(r.moved_nodes().begin(), r.moved_nodes().end()),
              std::vector<int>(expected[w].moved_nodes().begin(), expected[w].moved_nodes().end()))
        << w;
    EXPECT_EQ(to_vector(r.displacement()), to_vector(expected[w].displacement())) << w;
    EXPECT_EQ(r.base_window(), w - 1);
    EXPECT_EQ(r.commit(), expected[w].commit());
  }
  EXPECT_TRUE(track.finish().ok());
}

TEST_F(PersistenceTest, SigtermKeepsTheSessionsToo) {
  const std::string id = create_session(*stub_, grid_mesh(16));
  v1::StepResult r;
  ASSERT_TRUE(align_converged(*stub_, id, 0, &r).ok());
  const v1::GetMeshResponse before = get_mesh(*stub_, id);
  EXPECT_EQ(server_->terminate(), 0);
  start();
  expect_restored(before, get_mesh(*stub_, id), id);
}

class ReapedPersistenceTest : public PersistenceTest {
  std::vector<std::string> extra_args() const override { return {"--idle-timeout", "1"}; }
};

TEST_F(ReapedPersistenceTest, AReapedSessionIsDeletedFromTheState) {
  const std::string id = create_session(*stub_, grid_mesh(4));
  std::this_thread::sleep_for(2500ms);  // untouched: any call would count as a use
  ASSERT_EQ(get_mesh_status(*stub_, id).error_code(), grpc::StatusCode::NOT_FOUND);
  kill_and_restart();
  EXPECT_EQ(get_mesh_status(*stub_, id).error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST(StatelessServer, AnEmptyStateDirMeansNoPersistence) {
  auto server = std::make_unique<ServerProcess>(std::vector<std::string>{"--state-dir", ""});
  const int port = server->port();
  std::string id = create_session(*make_stub(server->address()), grid_mesh(4));
  server->kill_hard();
  server = std::make_unique<ServerProcess>(std::vector<std::string>{"--state-dir", ""},
                                           "127.0.0.1:" + std::to_string(port));
  EXPECT_EQ(get_mesh_status(*make_stub(server->address()), id).error_code(),
            grpc::StatusCode::NOT_FOUND);
}

TEST(StateDirectory, OneServerADirectory) {
  TempDir state;
  ServerProcess first(std::vector<std::string>{"--state-dir", state.path()});
  const ProcessResult second =
      run_process({RALIGN_SERVER_BINARY, "--listen", "127.0.0.1:0", "--state-dir", state.path()});
  EXPECT_EQ(second.exit_code, 1);
  EXPECT_TRUE(first.running());
}

}  // namespace
}  // namespace ralign::test
