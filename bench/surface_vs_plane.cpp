// Cold alignment on a surface next to the plane case of the same size: the
// terrain of 6,962 triangles (59 x 59 squares on [0,1]^2 lifted onto two
// hills) with its closed contour curve, and the same grid flat. One thread.
#include <benchmark/benchmark.h>

#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"

namespace {

void align(benchmark::State& state, const ralign::Mesh& mesh) {
  ralign::Aligner aligner(mesh);
  const std::vector<ralign::CurveSpec> curves = {ralign::terrain_curves()[0]};
  ralign::AlignReport last;
  for (auto _ : state) {
    ralign::Alignment a = aligner.solve(curves, ralign::Start::Cold);
    last = a.report;
  }
  state.counters["coverage"] = last.curves[0].coverage;
  state.counters["min_q"] = last.quality_after.min;
  state.counters["mean_q"] = last.quality_after.mean;
  state.counters["start_min_q"] = last.quality_before.min;
  state.counters["start_mean_q"] = last.quality_before.mean;
  state.counters["iterations"] = last.iterations;
}

void terrain(benchmark::State& state) { align(state, ralign::terrain_mesh()); }
void plane(benchmark::State& state) { align(state, ralign::triangulated_grid(59, 59, 0, 1, 0, 1)); }

}  // namespace

BENCHMARK(terrain)->Unit(benchmark::kMillisecond);
BENCHMARK(plane)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
