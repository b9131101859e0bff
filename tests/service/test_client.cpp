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

TEST(ClientRestart, ReconnectsAndReplaysALostSession) {
  const Mesh mesh = grid_mesh(20);
  std::vector<std::vector<CurveSpec>> frames;
  for (int k = 0; k < 6; ++k) frames.push_back(circle(0.45 + 0.015 * k, 0.5));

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

  auto server = std::make_unique<ServerProcess>();
  const int port = server->port();
  Client client(options_for(server->address()));
  client.open(mesh);
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(client.advance(frames[k]).aligned());
  // An implicit iteration left pending in the open window is replayed too.
  ASSERT_TRUE(client.advance(frames[3], 3, 0).aligned());

  // The server goes away with the session, and comes back on the same port
  // a moment later: the next step finds no server, reconnects, finds no
  // session, and replays.
  EXPECT_EQ(server->terminate(), 0);
  std::thread restart([&] {
    std::this_thread::sleep_for(300ms);
    server = std::make_unique<ServerProcess>(std::vector<std::string>{},
                                             "127.0.0.1:" + std::to_string(port));
  });
  struct Joiner {
    std::thread& t;
    ~Joiner() {
      if (t.joinable()) t.join();
    }
  } joiner{restart};
  for (int k = 4; k < 6; ++k) {
    const Step s = client.advance(frames[k]);
    if (k == 4 && restart.joinable()) restart.join();
    ASSERT_TRUE(s.aligned()) << s.message;
    EXPECT_LE(relative_difference(s.positions, expected[k].positions), 1e-12) << k;
    EXPECT_LE(relative_difference(s.displacement, expected[k].displacement), 1e-12) << k;
  }
  EXPECT_GE(client.reconnects(), 1);
  EXPECT_EQ(client.replays(), 1);
  EXPECT_LE(relative_difference(client.current_mesh().current, expected[5].positions), 1e-12);
}

}  // namespace
}  // namespace ralign::test
