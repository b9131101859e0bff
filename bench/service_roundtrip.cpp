// One time step through the service over loopback, as a solver sees it:
// ralign::Client::advance() against a real ralign-server on 127.0.0.1,
// pitching NACA0012 frames (sharp trailing edge, one degree a step) on the
// 8,364-triangle grid. Counters: the server's compute time per step, so that
// time minus compute is the protocol's share (messages, dense arrays).
//   round_trip/0  the server keeps its sessions in memory only (--state-dir '')
//   round_trip/1  with a state directory: every step closes the previous
//                 window, whose state the server writes to SQLite first
//   round_trip/2  the same with converged steps: each is written at once
#include <benchmark/benchmark.h>

#include <string>

#include "bench_server.hpp"
#include "ralign/client.hpp"
#include "ralign/demo_cases.hpp"

namespace {

void round_trip(benchmark::State& state) {
  const int mode = static_cast<int>(state.range(0));
  ralign::bench::TempDir dir;
  ralign::bench::Server server({"--state-dir", mode == 0 ? std::string() : dir.path()});
  ralign::ClientOptions options;
  options.server = server.address();
  ralign::Client client(options);
  client.open(ralign::naca0012_grid());
  std::vector<std::vector<ralign::CurveSpec>> frames;
  for (int step = 0; step <= 60; ++step)
    frames.push_back({ralign::naca0012_curve(step <= 30 ? step : 60 - step, true)});
  const bool converged = mode == 2;
  long window = 0;
  client.advance(frames[0], window, 0, converged);
  size_t k = 1;
  double compute = 0;
  int steps = 0, failed = 0;
  for (auto _ : state) {
    const ralign::Step s = client.advance(frames[k], ++window, 0, converged);
    compute += s.report.seconds;
    failed += !s.aligned();
    ++steps;
    k = k + 1 < frames.size() ? k + 1 : 1;
  }
  state.counters["compute_ms"] = 1e3 * compute / steps;
  state.counters["not_aligned"] = failed;
}

}  // namespace

BENCHMARK(round_trip)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(240);
BENCHMARK_MAIN();
