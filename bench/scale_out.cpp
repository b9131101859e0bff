// The figures of issue 28's scale-out targets, against the real engines on
// loopback (the test fixtures of tests/service/postgres.hpp start them):
//
//   store_latency   a NACA0012 step (Client::advance, converged, so each one
//                   is committed) through one server with the default SQLite
//                   store and through one with the PostgreSQL store, in
//                   alternating blocks of 60 steps: the median of each
//   takeover        two replicas on PostgreSQL behind HAProxy; a session
//                   steps through the proxy, the replica holding it is
//                   killed (SIGKILL), and the next step is timed from the
//                   kill to its answer (the proxy's redispatch, the client's
//                   retry, the other replica's load of the session): the
//                   NACA0012 grid, and the 980,000-triangle grid of
//                   ralign_bench_large (700 x 700) with a circle moving on it
//
//   proxy_load      three replicas on PostgreSQL behind HAProxy, loaded by
//                   ralign_bench_track_load --server <the proxy> (64
//                   closed-loop NACA0012 streams, --seconds S, 60 by
//                   default): its steps a second beside one server's
//                   without the proxy, and the replicas' CPU time a step
//
//   ralign_bench_scale_out [store_latency] [takeover] [--large] [proxy_load [--seconds S]]
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "postgres.hpp"
#include "ralign/client.hpp"
#include "ralign/demo_cases.hpp"

namespace {

using namespace ralign;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::vector<CurveSpec> pitching(long k) {
  const long deg = k % 60 <= 30 ? k % 60 : 60 - k % 60;
  return {naca0012_curve(static_cast<double>(deg), true)};
}

std::vector<CurveSpec> moving_circle(long k) {
  CurveSpec c;
  c.id = "circle";
  c.closed = true;
  const double cx = 0.4 + 0.001 * (k % 100), r = 0.05;
  for (int i = 0; i < 48; ++i)
    c.points.emplace_back(cx + r * std::cos(2 * M_PI * i / 48),
                          0.5 + r * std::sin(2 * M_PI * i / 48));
  return {c};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

ClientOptions options_for(const std::string& address) {
  ClientOptions o;
  o.server = address;
  o.retries = 10;
  o.retry_backoff = std::chrono::milliseconds(50);
  return o;
}

void store_latency() {
  test::PostgresCluster pg;
  test::ServerProcess sqlite;  // its own state directory
  const int metrics = test::free_port();
  test::ServerProcess shared(
      {"--state-url", pg.url(), "--metrics-listen", "127.0.0.1:" + std::to_string(metrics)});
  Client a(options_for(sqlite.address())), b(options_for(shared.address()));
  a.open(naca0012_grid());
  b.open(naca0012_grid());
  std::vector<double> ta, tb;
  long window = 0;
  for (int block = 0; block < 6; ++block) {  // 3 blocks of 60 each, alternating
    for (int k = 0; k < 60; ++k, ++window) {
      Client& c = block % 2 == 0 ? a : b;
      const long w = block % 2 == 0 ? static_cast<long>(ta.size()) : static_cast<long>(tb.size());
      const auto t0 = Clock::now();
      const Step s = c.advance(pitching(w), w, 0, true);
      (block % 2 == 0 ? ta : tb).push_back(seconds_since(t0));
      if (!s.aligned()) std::printf("  step %ld not aligned: %s\n", w, s.message.c_str());
    }
  }
  std::printf("store_latency: NACA0012, converged steps on loopback, median of %zu each:\n",
              ta.size());
  std::printf("  SQLite (--state-dir)   %.3f ms\n", 1e3 * median(ta));
  std::printf("  PostgreSQL (--state-url) %.3f ms  (+%.3f ms)\n", 1e3 * median(tb),
              1e3 * (median(tb) - median(ta)));
  // Where the difference goes: the server's own store timings, a mean by operation.
  const std::string m =
      test::run_process(
          {"/usr/bin/curl", "-s", "http://127.0.0.1:" + std::to_string(metrics) + "/metrics"})
          .out;
  for (const char* op : {"commit", "window", "confirm", "load", "insert"}) {
    const std::string sum = "ralign_store_seconds_sum{op=\"" + std::string(op) + "\"} ";
    const std::string count = "ralign_store_seconds_count{op=\"" + std::string(op) + "\"} ";
    const auto s_at = m.find(sum), c_at = m.find(count);
    if (s_at == std::string::npos || c_at == std::string::npos) continue;
    const double total = std::stod(m.substr(s_at + sum.size()));
    const double n = std::stod(m.substr(c_at + count.size()));
    if (n > 0) std::printf("    store %-8s %5.0f calls, mean %.3f ms\n", op, n, 1e3 * total / n);
  }
}

// The replica whose pid holds the session, from the row's holder ("host/pid").
pid_t holder_pid(const test::PostgresCluster& pg, const std::string& id) {
  const std::string h = pg.sql("SELECT holder FROM ralign_sessions WHERE id = '" + id + "'");
  const auto slash = h.rfind('/');
  return slash == std::string::npos ? -1 : std::stoi(h.substr(slash + 1));
}

void takeover(const char* name, const Mesh& mesh, std::vector<CurveSpec> (*frame)(long)) {
  test::PostgresCluster pg;
  std::vector<std::unique_ptr<test::ServerProcess>> replicas;
  std::vector<test::Haproxy::Backend> backends;
  for (int k = 0; k < 2; ++k) {
    const int metrics = test::free_port();
    replicas.push_back(std::make_unique<test::ServerProcess>(std::vector<std::string>{
        "--state-url", pg.url(), "--metrics-listen", "127.0.0.1:" + std::to_string(metrics)}));
    backends.push_back({replicas.back()->address(), metrics});
  }
  test::Haproxy proxy(backends);
  std::this_thread::sleep_for(std::chrono::seconds(2));  // both checked up
  Client client(options_for(proxy.address()));
  const auto t_open = Clock::now();
  client.open(mesh);
  const double open_s = seconds_since(t_open);
  for (long w = 0; w < 5; ++w) client.advance(frame(w), w, 0, true);
  const pid_t victim = holder_pid(pg, client.session_id());
  test::ServerProcess* killed = nullptr;
  for (auto& r : replicas)
    if (r->pid() == victim) killed = r.get();
  if (!killed) {
    std::printf("takeover %s: no replica holds the session\n", name);
    return;
  }
  const auto t_kill = Clock::now();
  killed->kill_hard();
  const Step s = client.advance(frame(5), 5, 0, true);
  const double took = seconds_since(t_kill);
  std::printf(
      "takeover %s (%d nodes, %zu triangles; CreateSession %.2f s): next step answered "
      "%.3f s after SIGKILL, %s, commit %ld, client reconnects %d\n",
      name, mesh.num_nodes(), mesh.triangles.size(), open_s, took,
      s.aligned() ? "aligned" : "NOT aligned", s.commit, client.reconnects());
}

// CPU seconds of a process (/proc/PID/stat utime + stime).
double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream fields(stat.substr(stat.rfind(')') + 2));
  std::string f;
  double t = 0;
  for (int k = 3; fields >> f && k <= 15; ++k)
    if (k >= 14) t += std::stod(f);
  return t / sysconf(_SC_CLK_TCK);
}

void proxy_load(const std::string& seconds) {
  test::PostgresCluster pg;
  std::vector<std::unique_ptr<test::ServerProcess>> replicas;
  std::vector<test::Haproxy::Backend> backends;
  for (int k = 0; k < 3; ++k) {
    const int metrics = test::free_port();
    replicas.push_back(std::make_unique<test::ServerProcess>(
        std::vector<std::string>{"--state-url", pg.url(), "--metrics-listen",
                                 "127.0.0.1:" + std::to_string(metrics), "--max-sessions", "0"}));
    backends.push_back({replicas.back()->address(), metrics});
  }
  test::Haproxy proxy(backends);
  std::this_thread::sleep_for(std::chrono::seconds(2));
  double cpu0 = 0;
  for (auto& r : replicas) cpu0 += cpu_seconds(r->pid());
  const test::ProcessResult through = test::run_process(
      {RALIGN_TRACK_LOAD, "--streams", "64", "--seconds", seconds, "--server", proxy.address()});
  double cpu1 = 0;
  for (auto& r : replicas) cpu1 += cpu_seconds(r->pid());
  std::printf("proxy_load: 3 replicas on PostgreSQL behind HAProxy\n%s", through.out.c_str());
  const auto at = through.out.find(": ");
  const long steps = at == std::string::npos ? 0 : std::stol(through.out.substr(at + 2));
  if (steps > 0) {
    std::printf("  the replicas' CPU a step: %.2f ms (HAProxy's and PostgreSQL's not counted)\n",
                1e3 * (cpu1 - cpu0) / steps);
  }
  const test::ProcessResult direct =
      test::run_process({RALIGN_TRACK_LOAD, "--streams", "64", "--seconds", seconds});
  std::printf("one server, its default store, no proxy\n%s", direct.out.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (test::postgres_bin_dir().empty() || test::Haproxy::binary().empty()) {
    std::printf("needs PostgreSQL and HAProxy (scripts/install-deps)\n");
    return 2;
  }
  bool latency = false, take = false, large = false, load = false;
  std::string seconds = "60";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    latency |= a == "store_latency";
    take |= a == "takeover";
    large |= a == "--large";
    load |= a == "proxy_load";
    if (a == "--seconds" && i + 1 < argc) seconds = argv[++i];
  }
  if (!latency && !take && !load) latency = take = true;
  if (load) proxy_load(seconds);
  if (latency) store_latency();
  if (take) {
    takeover("NACA0012", naca0012_grid(), pitching);
    if (large) takeover("700x700 grid", triangulated_grid(700, 700, 0, 1, 0, 1), moving_circle);
  }
  return 0;
}
