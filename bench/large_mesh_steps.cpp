// Warm and cold steps on a large mesh with a small moving curve: the case
// where a step should cost what its band costs, not what the mesh costs.
// A 700 x 700 uniform grid of [0,1]^2 (491,401 nodes, 980,000 triangles),
// a circle of radius 0.05 (48 points) moving 0.001 a step, one thread.
//   warm_step  Aligner::advance from the previous step's state
//   cold_step  Aligner::solve(Cold) from the reference mesh, same curves
// Building the aligner (mesh checks, topology, locator) is set-up, not timed.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "ralign/aligner.hpp"
#include "ralign/allocator.hpp"
#include "ralign/demo_cases.hpp"

namespace {

ralign::CurveSpec circle_at(int step) {
  ralign::CurveSpec c;
  c.id = "circle";
  c.closed = true;
  const double cx = 0.4 + 0.001 * (step % 100), cy = 0.5, r = 0.05;
  for (int k = 0; k < 48; ++k)
    c.points.emplace_back(cx + r * std::cos(2 * M_PI * k / 48),
                          cy + r * std::sin(2 * M_PI * k / 48));
  return c;
}

const ralign::Mesh& large_grid() {
  static const ralign::Mesh mesh = ralign::triangulated_grid(700, 700, 0, 1, 0, 1);
  return mesh;
}

void warm_step(benchmark::State& state) {
  ralign::Aligner aligner(large_grid());
  aligner.align({circle_at(0)});
  int step = 0, failed = 0;
  double worst = 1;
  for (auto _ : state) {
    ++step;
    if (step % 100 == 0) {  // the circle jumps back: start again, untimed
      state.PauseTiming();
      aligner.reset();
      aligner.align({circle_at(0)});
      ++step;
      state.ResumeTiming();
    }
    const ralign::AlignReport r = aligner.advance({circle_at(step)});
    failed += r.status != ralign::AlignStatus::Aligned;
    worst = std::min(worst, r.quality_after.min);
  }
  state.counters["not_aligned"] = failed;
  state.counters["worst_min_q"] = worst;
}

void cold_step(benchmark::State& state) {
  ralign::Aligner aligner(large_grid());
  int step = 0, failed = 0;
  double worst = 1;
  for (auto _ : state) {
    const ralign::Alignment a = aligner.solve({circle_at(++step)}, ralign::Start::Cold);
    failed += a.report.status != ralign::AlignStatus::Aligned;
    worst = std::min(worst, a.report.quality_after.min);
  }
  state.counters["not_aligned"] = failed;
  state.counters["worst_min_q"] = worst;
}

}  // namespace

BENCHMARK(warm_step)->Unit(benchmark::kMillisecond)->Iterations(60);
BENCHMARK(cold_step)->Unit(benchmark::kMillisecond)->Iterations(10);
// As ralign-server does: without it glibc maps and unmaps the step's large
// vectors, and a step costs from 15 to 75 ms depending on the heap's history.
int main(int argc, char** argv) {
  ralign::keep_step_buffers_on_heap();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
