// Scaled out for real on loopback: PostgreSQL, three ralign-server replicas
// on it, HAProxy with docker/haproxy.cfg in front, and 16 solvers
// (ralign::Client, explicit coupling) on the NACA0012 pitching case through
// the proxy. A replica is killed with SIGKILL mid-run and started again,
// another stopped (scale 3 -> 2) and started again (2 -> 3): every step of
// every solver must be the one a single server gives, bit for bit, none
// lost and none doubled. Skips when PostgreSQL or HAProxy is missing.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <map>
#include <mutex>
#include <thread>

#include "postgres.hpp"
#include "ralign/client.hpp"
#include "ralign/demo_cases.hpp"

namespace ralign::test {
namespace {

using namespace std::chrono_literals;

constexpr int kSolvers = 16;
// ThreadSanitizer's servers run several times slower: fewer steps there,
// the same kill and scale-down.
#if defined(__SANITIZE_THREAD__)
constexpr long kSteps = 15;
#else
constexpr long kSteps = 40;
#endif

std::vector<CurveSpec> pitching(long k) {
  const long deg = k % 60 <= 30 ? k % 60 : 60 - k % 60;  // 0 -> 30 -> 0 degrees
  return {naca0012_curve(static_cast<double>(deg), true)};
}

// A solver's run: window k's positions, k = 0 .. kSteps - 1, each committed
// (converged) at once.
using Positions = std::vector<std::vector<double>>;

Positions solve(const std::string& address, long first, std::atomic<long>* steps_done = nullptr) {
  ClientOptions o;
  o.server = address;
  o.retries = 10;
  o.retry_backoff = 100ms;
  o.deadline = 60s;
  Client client(o);
  client.open(naca0012_grid());
  Positions run;
  for (long k = 0; k < kSteps; ++k) {
    const Step s = client.advance(pitching(first + k), k, 0, true);
    EXPECT_TRUE(s.aligned()) << "window " << k << ": " << s.message;
    EXPECT_TRUE(s.committed) << "window " << k;
    EXPECT_EQ(s.commit, k + 1) << "window " << k << ": a step lost or doubled";
    run.push_back(s.positions);
    if (steps_done) ++*steps_done;
  }
  return run;
}

// GET path on 127.0.0.1:port; the body.
std::string http_get(int port, const std::string& path) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<uint16_t>(port));
  std::string out;
  if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) {
    const std::string request = "GET " + path + " HTTP/1.0\r\nHost: localhost\r\n\r\n";
    if (write(fd, request.data(), request.size()) == static_cast<ssize_t>(request.size())) {
      char buf[4096];
      for (ssize_t n; (n = read(fd, buf, sizeof buf)) > 0;) out.append(buf, n);
    }
  }
  close(fd);
  const auto body = out.find("\r\n\r\n");
  return body == std::string::npos ? out : out.substr(body + 4);
}

// The value of an unlabelled sample in Prometheus text.
double sample(const std::string& text, const std::string& name) {
  const auto at = text.find("\n" + name + " ");
  return at == std::string::npos ? -1 : std::stod(text.substr(at + name.size() + 2));
}

class ScaleOutTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (postgres_bin_dir().empty()) GTEST_SKIP() << "PostgreSQL is not installed (postgresql)";
    if (Haproxy::binary().empty()) GTEST_SKIP() << "HAProxy is not installed (haproxy)";
    pg_ = std::make_unique<PostgresCluster>();
    for (int k = 0; k < 3; ++k) {
      ports_.push_back({free_port(), free_port()});
      start(k);
    }
    std::vector<Haproxy::Backend> backends;
    for (int k = 0; k < 3; ++k)
      backends.push_back({"127.0.0.1:" + std::to_string(ports_[k].first), ports_[k].second});
    proxy_ = std::make_unique<Haproxy>(backends);
  }
  // Replica k on its own ports, so that the proxy finds it again.
  void start(int k) {
    if (replicas_.size() <= static_cast<std::size_t>(k)) replicas_.resize(k + 1);
    replicas_[k] = std::make_unique<ServerProcess>(
        std::vector<std::string>{"--state-url", pg_->url(), "--metrics-listen",
                                 "127.0.0.1:" + std::to_string(ports_[k].second)},
        "127.0.0.1:" + std::to_string(ports_[k].first));
  }
  // Blocks until `n` steps are done in all.
  static void wait_for(const std::atomic<long>& done, long n) {
    while (done < n) std::this_thread::sleep_for(5ms);
  }

  std::unique_ptr<PostgresCluster> pg_;
  std::vector<std::pair<int, int>> ports_;  // gRPC and metrics port of each replica
  std::vector<std::unique_ptr<ServerProcess>> replicas_;
  std::unique_ptr<Haproxy> proxy_;
};

TEST_F(ScaleOutTest, SixteenSolversThroughTheProxyOutliveAKillAndAScaleDown) {
  // What one server gives each solver (solver s starts at frame 3 s).
  std::map<long, Positions> expected;
  {
    ServerProcess single;
    for (int s = 0; s < kSolvers; ++s) {
      if (!expected.count(3 * s % 60)) expected[3 * s % 60] = solve(single.address(), 3 * s % 60);
    }
  }

  std::atomic<long> done{0};
  std::vector<Positions> runs(kSolvers);
  std::vector<std::thread> solvers;
  for (int s = 0; s < kSolvers; ++s)
    solvers.emplace_back([&, s] {
      try {
        runs[s] = solve(proxy_->address(), 3 * s % 60, &done);
      } catch (const ClientError& e) {
        ADD_FAILURE() << "solver " << s << ": code " << e.code << ": " << e.what();
        done += kSteps;  // so that the phases below do not wait for it
      }
    });

  const long all = kSolvers * kSteps;
  wait_for(done, all / 5);
  replicas_[0]->kill_hard();  // mid-stream: its sessions move to the others
  wait_for(done, 2 * all / 5);
  start(0);  // back: the hash moves them back, and they are taken over again
  wait_for(done, 3 * all / 5);
  EXPECT_EQ(replicas_[1]->terminate(), 0);  // scale 3 -> 2
  wait_for(done, 4 * all / 5);
  start(1);  // 2 -> 3
  for (auto& t : solvers) t.join();

  for (int s = 0; s < kSolvers; ++s) {
    const Positions& want = expected[3 * s % 60];
    ASSERT_EQ(runs[s].size(), want.size()) << "solver " << s;
    for (std::size_t k = 0; k < want.size(); ++k)
      EXPECT_EQ(runs[s][k], want[k]) << "solver " << s << " window " << k;
  }

  // The sessions moved, and the metrics say so.
  double takeovers = 0;
  for (int k = 0; k < 3; ++k) {
    const std::string m = http_get(ports_[k].second, "/metrics");
    EXPECT_NE(m.find("ralign_steps_total{status=\"aligned\"}"), std::string::npos);
    takeovers += std::max(0.0, sample(m, "ralign_lease_takeovers_total"));
    EXPECT_EQ(sample(m, "ralign_unrouted_calls_total"), 0) << "a call without x-ralign-session";
  }
  EXPECT_GT(takeovers, 0);
  // Every client closed its session at the end, on whichever replica held it.
  EXPECT_EQ(pg_->sql("SELECT count(*) FROM ralign_sessions"), "0\n");
  EXPECT_EQ(http_get(ports_[2].second, "/healthz"), "serving\n");
}

}  // namespace
}  // namespace ralign::test
