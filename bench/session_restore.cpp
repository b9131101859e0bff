// How long a restarted ralign-server takes to restore its sessions: 64
// sessions on the NACA0012 grid (4,316 nodes, 8,364 triangles), each
// committed after 10 converged steps of the pitching motion, in one state
// directory; each iteration starts the server on it and times fork to
// "listening on" (the server restores every session before it listens).
//   restart/0   an empty state directory, for the start-up alone
//   restart/64  the 64 sessions
// Counters: sessions restored, the database's size.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "bench_server.hpp"
#include "ralign/client.hpp"
#include "ralign/demo_cases.hpp"

namespace {

// Fills dir with n sessions, each 10 windows into the pitching motion.
void make_sessions(const std::string& dir, int n) {
  ralign::bench::Server server({"--state-dir", dir, "--max-sessions", "0"});
  std::vector<ralign::Client> clients;
  for (int s = 0; s < n; ++s) {
    ralign::ClientOptions options;
    options.server = server.address();
    clients.emplace_back(options);
    clients.back().open(ralign::naca0012_grid());
    for (int w = 0; w < 10; ++w)
      clients.back().advance({ralign::naca0012_curve(w + s % 5, true)}, w, 0, true);
    clients.back().detach();  // the session stays
  }
}

void restart(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  ralign::bench::TempDir dir;
  make_sessions(dir.path(), n);
  double seconds = 0;
  int runs = 0;
  for (auto _ : state) {
    ralign::bench::Server server({"--state-dir", dir.path(), "--max-sessions", "0"});
    seconds += server.seconds_to_listen();
    ++runs;
    state.PauseTiming();
    server.stop();
    state.ResumeTiming();
  }
  state.counters["to_listen_ms"] = 1e3 * seconds / runs;
  state.counters["sessions"] = n;
  std::uintmax_t bytes = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir.path())) bytes += f.file_size();
  state.counters["state_MiB"] = bytes / 1048576.0;
}

}  // namespace

BENCHMARK(restart)->Arg(0)->Arg(64)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK_MAIN();
