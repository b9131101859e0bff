// Warm start against cold alignment on the pitching NACA0012 motion (the
// service's workload): 0 -> 30 -> 0 degrees, one degree a step, sharp
// trailing edge, on the in-memory 8,364-triangle grid, one thread.
//   warm_step  Aligner::advance from the previous step's committed state
//   cold_step  Aligner::solve(Cold) from the reference mesh, same curves
// Counters: worst minimum quality over the steps, fallbacks to cold,
// steps not aligned (must be 0).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"

namespace {

std::vector<std::vector<ralign::CurveSpec>> pitching_frames() {
  std::vector<std::vector<ralign::CurveSpec>> frames;
  for (int step = 0; step <= 60; ++step)
    frames.push_back({ralign::naca0012_curve(step <= 30 ? step : 60 - step, true)});
  return frames;
}

void warm_step(benchmark::State& state) {
  const auto frames = pitching_frames();
  ralign::Aligner aligner(ralign::naca0012_grid());
  aligner.align(frames[0]);
  size_t k = 1;
  double worst = 1;
  int fallbacks = 0, failed = 0, steps = 0;
  for (auto _ : state) {
    const ralign::AlignReport r = aligner.advance(frames[k]);
    worst = std::min(worst, r.quality_after.min);
    fallbacks += r.fell_back_to_cold;
    failed += r.status != ralign::AlignStatus::Aligned;
    ++steps;
    k = k + 1 < frames.size() ? k + 1 : 1;
    if (k == 1) {  // the motion starts again from 0 degrees
      state.PauseTiming();
      aligner.reset();
      aligner.align(frames[0]);
      state.ResumeTiming();
    }
  }
  state.counters["worst_min_q"] = worst;
  state.counters["fallbacks"] = fallbacks;
  state.counters["not_aligned"] = failed;
  state.counters["steps"] = steps;
}

void cold_step(benchmark::State& state) {
  const auto frames = pitching_frames();
  ralign::Aligner aligner(ralign::naca0012_grid());
  size_t k = 1;
  double worst = 1;
  int failed = 0;
  for (auto _ : state) {
    const ralign::Alignment a = aligner.solve(frames[k], ralign::Start::Cold);
    worst = std::min(worst, a.report.quality_after.min);
    failed += a.report.status != ralign::AlignStatus::Aligned;
    k = k + 1 < frames.size() ? k + 1 : 1;
  }
  state.counters["worst_min_q"] = worst;
  state.counters["not_aligned"] = failed;
}

}  // namespace

BENCHMARK(warm_step)->Unit(benchmark::kMillisecond)->Iterations(240);
BENCHMARK(cold_step)->Unit(benchmark::kMillisecond)->Iterations(120);
BENCHMARK_MAIN();
