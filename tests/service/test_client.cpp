// ralign::Client against the real server: explicit and implicit coupling,
// deadlines, and surviving a server restart.
#include <filesystem>
#include <thread>

#include "ralign/client.hpp"
#include "ralign/io/mesh_io.hpp"
#include "support.hpp"

namespace ralign::test {
namespace {

using namespace std::chrono_literals;

using ClientTest = ServiceTest;

ClientOptions options_for(const std::string& address) {
  ClientOptions o;
  o.server = address;
  o.deadline = 120s;
  o.connect_timeout = 2s;
  o.retry_backoff = 50ms;
  return o;
}

TEST_F(ClientTest, AdvanceGivesDenseDisplacementsFromTheBase) {
  const Mesh mesh = grid_mesh(20);
  Client client(options_for(server_->address()));
  const SessionInfo info = client.open(mesh);
  EXPECT_EQ(info.nodes, mesh.num_nodes());
  EXPECT_EQ(info.id, client.session_id());
  std::vector<double> solver = xyz_of(mesh);  // the solver's own mesh
  for (int k = 0; k < 8; ++k) {
    const Step s = client.advance(circle(0.45 + 0.01 * k, 0.5));
    ASSERT_TRUE(s.aligned()) << k << ": " << s.message;
    EXPECT_EQ(s.window, k);
    // Explicit coupling: the step's window starts where the solver's mesh is
    // (the previous step's result), so the displacement is the increment.
    const std::vector<double>& base = client.base();
    EXPECT_LE(relative_difference(base, solver), 1e-15);
    ASSERT_EQ(s.displacement.size(), solver.size());
    for (std::size_t i = 0; i < solver.size(); ++i) solver[i] = base[i] + s.displacement[i];
    EXPECT_LE(relative_difference(solver, s.positions), 1e-15);
    EXPECT_LE(relative_difference(s.positions, client.current_mesh().current), 1e-12);
    EXPECT_EQ(s.report.curves.size(), 1u);
    EXPECT_EQ(s.report.quality_after.inverted, 0);
  }
  EXPECT_EQ(client.reconnects(), 0);
}

TEST_F(ClientTest, ImplicitCouplingIterationsShareTheBase) {
  const Mesh mesh = grid_mesh(20);
  Client client(options_for(server_->address()));
  client.open(xyz_of(mesh), [&] {
    std::vector<int> t;
    for (const auto& tri : mesh.triangles) t.insert(t.end(), tri.begin(), tri.end());
    return t;
  }());
  const Step w0 = client.advance(circle(0.5, 0.5), 0, 0);
  ASSERT_TRUE(w0.aligned());
  EXPECT_EQ(client.base(), xyz_of(mesh));  // window 0 still open
  const Step i0 = client.advance(circle(0.52, 0.5), 1, 0);
  EXPECT_EQ(client.base(), w0.positions);  // window 1 committed window 0
  const Step i1 = client.advance(circle(0.53, 0.5), 1, 1);
  ASSERT_TRUE(i0.aligned());
  ASSERT_TRUE(i1.aligned());
  EXPECT_EQ(client.base(), w0.positions);
  for (std::size_t k = 0; k < i1.positions.size(); ++k) {
    EXPECT_EQ(i1.positions[k], w0.positions[k] + i1.displacement[k]);
  }
  const SessionMesh m = client.current_mesh();
  EXPECT_LE(relative_difference(m.committed, w0.positions), 1e-12);
  EXPECT_LE(relative_difference(m.current, i1.positions), 1e-12);
  EXPECT_EQ(m.window, 1);
}

TEST_F(ClientTest, RefusedCurvesGiveARejectedStep) {
  Client client(options_for(server_->address()));
  client.open(grid_mesh(20));
  ASSERT_TRUE(client.advance(circle(0.5, 0.5)).aligned());
  const std::vector<double> base = client.base();
  const Step s = client.advance(circle(1.5, 0.5));
  EXPECT_EQ(s.status, AlignStatus::Rejected);
  EXPECT_FALSE(s.message.empty());
  EXPECT_EQ(s.displacement, std::vector<double>(base.size(), 0.0));
  EXPECT_EQ(client.base(), base);
  EXPECT_TRUE(client.advance(circle(0.51, 0.5)).aligned());
}

TEST_F(ClientTest, OpenFileAndReset) {
  const Mesh mesh = grid_mesh(12);
  const auto path = std::filesystem::temp_directory_path() /
                    ("ralign_client_test_" + std::to_string(getpid()) + ".vtu");
  io::write_mesh(path.string(), mesh);
  Client client(options_for(server_->address()));
  const SessionInfo info = client.open_file(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(info.nodes, mesh.num_nodes());
  EXPECT_EQ(client.reference(), xyz_of(mesh));
  ASSERT_TRUE(client.advance(circle(0.5, 0.5)).aligned());
  ASSERT_TRUE(client.advance(circle(0.51, 0.5)).aligned());
  client.reset();
  EXPECT_EQ(client.base(), xyz_of(mesh));
  EXPECT_FALSE(client.window().has_value());
  EXPECT_EQ(client.current_mesh().current, xyz_of(mesh));
  EXPECT_THROW(client.open_file("/nonexistent/mesh.msh"), InputError);
}

TEST_F(ClientTest, DeadlinesApplyToEveryCall) {
  Client client(options_for(server_->address()));
  // A mesh whose alignment takes the server far longer than the deadline:
  // with a tiny mesh a deadline of 0 could still lose the race to the answer.
  client.open(grid_mesh(160));
  client.set_deadline(1ms);
  try {
    client.advance(circle(0.5, 0.5));
    FAIL() << "no deadline error";
  } catch (const ClientError& e) {
    EXPECT_EQ(e.code, grpc::StatusCode::DEADLINE_EXCEEDED);
    EXPECT_TRUE(e.unreachable());
  }
  client.set_deadline(120s);
  EXPECT_TRUE(client.advance(circle(0.5, 0.5)).aligned());
}

TEST(ClientUnreachable, OpenThrowsUnreachable) {
  ClientOptions o;
  o.server = "127.0.0.1:1";  // nothing listens there
  o.retries = 1;
  o.retry_backoff = 10ms;
  o.connect_timeout = 200ms;
  o.deadline = 2s;
  Client client(o);
  try {
    client.open(grid_mesh(4));
    FAIL() << "opened a session on nothing";
  } catch (const ClientError& e) {
    EXPECT_TRUE(e.unreachable()) << e.what();
  }
  EXPECT_THROW(check_health(o.server, 1s), ClientError);
}

// A server on `port` (0: any) over `state_dir` ("" for none).
std::unique_ptr<ServerProcess> server_on(int port, const std::string& state_dir) {
  return std::make_unique<ServerProcess>(std::vector<std::string>{"--state-dir", state_dir},
                                         "127.0.0.1:" + std::to_string(port));
}

// Restarts *server on its port after a moment, in a thread joined by the destructor.
class Restart {
 public:
  Restart(std::unique_ptr<ServerProcess>& server, const std::string& state_dir)
      : port_(server->port()), thread_([&server, state_dir, port = port_] {
          std::this_thread::sleep_for(300ms);
          server = server_on(port, state_dir);
        }) {}
  ~Restart() { join(); }
  void join() {
    if (thread_.joinable()) thread_.join();
  }

 private:
  int port_;
  std::thread thread_;
};

std::vector<std::vector<CurveSpec>> moving_circle(int n) {
  std::vector<std::vector<CurveSpec>> frames;
  for (int k = 0; k < n; ++k) frames.push_back(circle(0.45 + 0.015 * k, 0.5));
  return frames;
}

TEST(ClientRestart, FindsItsSessionRestoredAndSendsTheLostIterationAgain) {
  const Mesh mesh = grid_mesh(20);
  const auto frames = moving_circle(6);

  // The run without interruption, for reference.
  std::vector<Step> expected;
  {
    ServerProcess server;
    Client client(options_for(server.address()));
    client.open(mesh);
    for (const auto& f : frames) expected.push_back(client.advance(f));
    client.close();
    EXPECT_EQ(server.terminate(), 0);
  }

  TempDir state;
  auto server = server_on(0, state.path());
  Client client(options_for(server->address()));
  client.open(mesh);
  const std::string id = client.session_id();
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(client.advance(frames[k]).aligned());
  // An implicit iteration left pending in the open window: the crash loses it.
  ASSERT_TRUE(client.advance(frames[3], 3, 0).aligned());

  // kill -9, and the server is back on the same port and state a moment
  // later: the next step finds no server, reconnects, finds the session
  // with window 3 but without its pending iteration, sends that iteration
  // again, then its own step.
  server->kill_hard();
  Restart restart(server, state.path());
  for (int k = 4; k < 6; ++k) {
    const Step s = client.advance(frames[k]);
    if (k == 4) restart.join();
    ASSERT_TRUE(s.aligned()) << s.message;
    EXPECT_EQ(s.positions, expected[k].positions) << k;
    EXPECT_EQ(s.displacement, expected[k].displacement) << k;
    EXPECT_EQ(s.commit, expected[k].commit) << k;
  }
  EXPECT_EQ(client.session_id(), id);
  EXPECT_GE(client.reconnects(), 1);
  EXPECT_EQ(client.resends(), 1);
  EXPECT_EQ(client.recreations(), 0);
  EXPECT_EQ(client.current_mesh().current, expected[5].positions);
}

TEST(ClientRestart, ASessionLostForGoodIsOpenedAnew) {
  const Mesh mesh = grid_mesh(20);
  const auto frames = moving_circle(4);
  auto server = server_on(0, "");  // no state: a restart loses every session
  Client client(options_for(server->address()));
  client.open(mesh);
  for (int k = 0; k < 2; ++k) ASSERT_TRUE(client.advance(frames[k]).aligned());
  const std::string lost = client.session_id();
  EXPECT_EQ(server->terminate(), 0);
  Restart restart(server, "");
  const Step s = client.advance(frames[2]);
  restart.join();
  const std::vector<double>& base = client.base();  // the solver's mesh at the start of window 2
  ASSERT_TRUE(s.aligned()) << s.message;
  EXPECT_NE(client.session_id(), lost);
  EXPECT_EQ(client.recreations(), 1);
  // The new session aligned from the reference mesh, and the displacement
  // still leads from the solver's mesh to the positions.
  EXPECT_EQ(s.base_window, -1);
  ASSERT_EQ(s.displacement.size(), base.size());
  for (std::size_t i = 0; i < base.size(); ++i) {
    EXPECT_DOUBLE_EQ(base[i] + s.displacement[i], s.positions[i]) << i;
  }
  EXPECT_TRUE(client.advance(frames[3]).aligned());
}

TEST_F(ClientTest, AttachTakesOverASessionAndConvergedStepsCommit) {
  const Mesh mesh = grid_mesh(20);
  const auto frames = moving_circle(4);
  std::string id;
  std::vector<double> committed;
  {
    Client first(options_for(server_->address()));
    first.open(mesh);
    const Step s0 = first.advance(frames[0], 0, 0, true);
    ASSERT_TRUE(s0.aligned());
    EXPECT_TRUE(s0.committed);
    EXPECT_EQ(first.base(), s0.positions);  // committed at once
    EXPECT_EQ(s0.commit, 1);
    id = first.session_id();
    committed = s0.positions;
    first.detach();  // a solver that stops and comes back from its checkpoint
  }
  Client again(options_for(server_->address()));
  again.attach(id);
  EXPECT_EQ(again.session_id(), id);
  EXPECT_EQ(again.base(), committed);
  EXPECT_EQ(again.reference(), xyz_of(mesh));
  EXPECT_EQ(again.window(), 0);
  const Step s1 = again.advance(frames[1], 1, 0, true);
  ASSERT_TRUE(s1.aligned());
  EXPECT_EQ(s1.base_window, 0);
  EXPECT_EQ(s1.base_commit, 1);
  for (std::size_t i = 0; i < committed.size(); ++i) {
    EXPECT_EQ(committed[i] + s1.displacement[i], s1.positions[i]) << i;
  }
  // A closed window takes no more iterations.
  EXPECT_EQ(again.advance(frames[2], 1, 1).status, AlignStatus::Rejected);
  EXPECT_THROW(again.attach("00000000000000000000000000000000"), ClientError);
}

}  // namespace
}  // namespace ralign::test
