// One time step through the service over loopback, as a solver sees it:
// ralign::Client::advance() against a real ralign-server on 127.0.0.1,
// pitching NACA0012 frames (sharp trailing edge, one degree a step) on the
// 8,364-triangle grid. Counters: the server's compute time per step, so that
// time minus compute is the protocol's share (messages, dense arrays).
//   round_trip/0  the server keeps its sessions in memory only (--state-dir '')
//   round_trip/1  with a state directory: every step closes the previous
//                 window, whose state the server writes to SQLite first
//   round_trip/2  the same with converged steps: each is written at once
//   large_step/0,1,2  the same three on the 980,000-triangle grid of
//                 ralign_bench_large (700 x 700, a circle of radius 0.05
//                 moving 0.001 a step): what a commit costs when the mesh
//                 is large and the step moves a small part of it
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "bench_server.hpp"
#include "ralign/client.hpp"
#include "ralign/demo_cases.hpp"

namespace {

// Steps of frame(1), frame(2), ... after frame(0), each its own window,
// through a server without a state directory (state.range(0) = 0), with one
// (1), or with one and converged steps (2).
template <class Frame>
void steps(benchmark::State& state, const ralign::Mesh& mesh, Frame frame) {
  const int mode = static_cast<int>(state.range(0));
  ralign::bench::TempDir dir;
  ralign::bench::Server server({"--state-dir", mode == 0 ? std::string() : dir.path()});
  ralign::ClientOptions options;
  options.server = server.address();
  ralign::Client client(options);
  client.open(mesh);
  const bool converged = mode == 2;
  long window = 0;
  client.advance(frame(0), window, 0, converged);
  double compute = 0;
  int steps = 0, failed = 0;
  for (auto _ : state) {
    const ralign::Step s = client.advance(frame(steps + 1), ++window, 0, converged);
    compute += s.report.seconds;
    failed += !s.aligned();
    ++steps;
  }
  state.counters["compute_ms"] = 1e3 * compute / steps;
  state.counters["not_aligned"] = failed;
}

void round_trip(benchmark::State& state) {
  std::vector<std::vector<ralign::CurveSpec>> frames;
  for (int step = 0; step <= 60; ++step)
    frames.push_back({ralign::naca0012_curve(step <= 30 ? step : 60 - step, true)});
  // 1 to 60, then from 1 again.
  steps(state, ralign::naca0012_grid(),
        [&](int k) { return frames[k == 0 ? 0 : (k - 1) % 60 + 1]; });
}

void large_step(benchmark::State& state) {
  steps(state, ralign::triangulated_grid(700, 700, 0, 1, 0, 1), [](int k) {
    ralign::CurveSpec c;
    c.id = "circle";
    c.closed = true;
    const double cx = 0.4 + 0.001 * (k % 100), r = 0.05;
    for (int i = 0; i < 48; ++i)
      c.points.emplace_back(cx + r * std::cos(2 * M_PI * i / 48),
                            0.5 + r * std::sin(2 * M_PI * i / 48));
    return std::vector<ralign::CurveSpec>{c};
  });
}

}  // namespace

BENCHMARK(round_trip)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(240);
BENCHMARK(large_step)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(40);
BENCHMARK_MAIN();
