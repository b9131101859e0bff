// The shared store (ralign-server --state-url, server/pg_store.hpp) on a
// real PostgreSQL on loopback: replicas take sessions over from each other
// with their windows, a replica that lost a session's lease cannot write it,
// and a database that goes down makes the server answer UNAVAILABLE and
// lose nothing committed. Skips when PostgreSQL is not installed.
#include <memory>

#include "pg_store.hpp"
#include "postgres.hpp"
#include "ralign/demo_cases.hpp"
#include "state_codec.hpp"

namespace ralign::test {
namespace {

// One NACA0012 pitching frame, a degree a step.
std::vector<CurveSpec> pitching(long k) {
  return {naca0012_curve(static_cast<double>(k % 31), true)};
}

v1::AlignRequest step(const std::string& session, long window, int iteration, bool converged,
                      std::optional<long> expect_base_commit) {
  v1::AlignRequest r = align_request(session, pitching(window + iteration), window, iteration);
  r.set_converged(converged);
  r.set_include_positions(true);
  if (expect_base_commit) r.set_expect_base_commit(*expect_base_commit);
  return r;
}

class SharedStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (postgres_bin_dir().empty()) GTEST_SKIP() << "PostgreSQL is not installed (postgresql)";
    pg_ = std::make_unique<PostgresCluster>();
  }
  std::unique_ptr<ServerProcess> replica() {
    return std::make_unique<ServerProcess>(std::vector<std::string>{"--state-url", pg_->url()});
  }
  std::unique_ptr<PostgresCluster> pg_;
};

// The steps of a session's life on one server with its own SQLite store: what
// the replicas must give, bit for bit.
std::vector<std::vector<double>> reference_run(const std::vector<v1::AlignRequest>& steps) {
  ServerProcess single;
  auto stub = make_stub(single.address());
  const std::string session = create_session(*stub, naca0012_grid());
  std::vector<std::vector<double>> out;
  for (v1::AlignRequest r : steps) {
    r.set_session_id(session);
    v1::StepResult result;
    EXPECT_TRUE(send(*stub, r, &result).ok());
    out.push_back(to_vector(result.positions()));
  }
  return out;
}

TEST_F(SharedStoreTest, ReplicasTakeASessionOverWithItsWindows) {
  auto a = replica();
  auto b = replica();
  auto to_a = make_stub(a->address());
  auto to_b = make_stub(b->address());
  const std::string id = create_session(*to_a, naca0012_grid());

  // Implicit coupling on A: two iterations of window 0, then window 1, which
  // commits window 0's last (commit 1) and leaves its own pending.
  std::vector<v1::AlignRequest> life = {step(id, 0, 0, false, 0), step(id, 0, 1, false, 0),
                                        step(id, 1, 0, false, 1)};
  std::vector<std::vector<double>> got;
  for (const auto& r : life) {
    v1::StepResult result;
    ASSERT_TRUE(send(*to_a, r, &result).ok());
    ASSERT_EQ(result.status(), v1::StepResult::ALIGNED) << result.message();
    got.push_back(to_vector(result.positions()));
  }

  // B takes the session over: window 1's pending iteration stayed in A's
  // memory, so a step that expects it is refused, nothing changed ...
  v1::StepResult result;
  EXPECT_EQ(send(*to_b, step(id, 2, 0, false, 2), &result).error_code(), grpc::StatusCode::ABORTED);
  // ... and the client sends that iteration again: the same positions.
  ASSERT_TRUE(send(*to_b, step(id, 1, 0, false, 1), &result).ok());
  EXPECT_EQ(to_vector(result.positions()), got.back());
  life.push_back(step(id, 2, 0, true, 2));  // converged: commit 3
  ASSERT_TRUE(send(*to_b, life.back(), &result).ok());
  EXPECT_TRUE(result.committed());
  EXPECT_EQ(result.commit(), 3);
  got.push_back(to_vector(result.positions()));

  // A's copy is stale (commit 1); called again, A takes the session back
  // from the store and goes on from B's commit.
  life.push_back(step(id, 3, 0, true, 3));
  ASSERT_TRUE(send(*to_a, life.back(), &result).ok()) << "A must take the session back";
  EXPECT_EQ(result.base_commit(), 3);
  got.push_back(to_vector(result.positions()));

  const auto expected = reference_run(life);
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) EXPECT_EQ(got[k], expected[k]) << "step " << k;
  EXPECT_EQ(get_mesh(*to_b, id).commit(), 4);  // B takes it back in turn, at the last commit
}

TEST_F(SharedStoreTest, AReplicaThatLostTheLeaseCannotWrite) {
  using server::LeaseLost;
  using server::PgStore;
  PgStore a(pg_->url(), "replica-a"), b(pg_->url(), "replica-b");
  const std::string id = "0123456789abcdef0123456789abcdef";
  a.insert(id, "", grid_mesh(4), AlignOptions{}, {});
  EXPECT_EQ(a.epoch_of(id), 1);
  ASSERT_TRUE(b.take_over(id).has_value());
  EXPECT_EQ(b.epoch_of(id), 2);

  server::WindowState marks;
  marks.window = 5;
  EXPECT_THROW(a.save_window(id, marks), LeaseLost);
  EXPECT_THROW(a.save_commit(id, marks, nullptr), LeaseLost);
  EXPECT_THROW(a.remove(id), LeaseLost);
  EXPECT_FALSE(a.confirm(id));
  EXPECT_EQ(a.lost({id}), std::vector<std::string>{id});
  EXPECT_TRUE(b.confirm(id));
  EXPECT_TRUE(b.lost({id}).empty());

  marks.window = 1;
  b.save_window(id, marks);
  EXPECT_EQ(pg_->sql("SELECT window_number, epoch, holder FROM ralign_sessions"),
            "1|2|replica-b\n");
  // Taking it back raises the epoch again; then B is the stale one.
  ASSERT_TRUE(a.take_over(id).has_value());
  EXPECT_THROW(b.save_window(id, marks), LeaseLost);
  EXPECT_FALSE(b.take_over("ffffffffffffffffffffffffffffffff").has_value());
}

TEST_F(SharedStoreTest, UnavailableWhilePostgresIsDownAndNothingCommittedIsLost) {
  auto a = replica();
  auto stub = make_stub(a->address());
  const std::string id = create_session(*stub, naca0012_grid());
  std::vector<v1::AlignRequest> life;
  std::vector<std::vector<double>> got;
  v1::StepResult result;
  for (long w = 0; w < 3; ++w) {
    life.push_back(step(id, w, 0, true, w));
    ASSERT_TRUE(send(*stub, life.back(), &result).ok());
    got.push_back(to_vector(result.positions()));
  }

  pg_->stop();
  EXPECT_EQ(send(*stub, step(id, 3, 0, true, 3), &result).error_code(),
            grpc::StatusCode::UNAVAILABLE);
  EXPECT_EQ(get_mesh_status(*stub, id).error_code(), grpc::StatusCode::UNAVAILABLE);
  pg_->start();

  life.push_back(step(id, 3, 0, true, 3));
  ASSERT_TRUE(send(*stub, life.back(), &result).ok());
  got.push_back(to_vector(result.positions()));
  EXPECT_EQ(got, reference_run(life));

  // Every commit is in the database: a replica that never saw the session
  // loads it at commit 4 with the last step's positions.
  a->kill_hard();
  auto b = replica();
  const v1::GetMeshResponse mesh = get_mesh(*make_stub(b->address()), id);
  EXPECT_EQ(mesh.commit(), 4);
  EXPECT_EQ(to_vector(mesh.committed_xyz()), got.back());
}

}  // namespace
}  // namespace ralign::test
