// The Turek-Hron flag on its cylinder (examples/meshes/turek_hron.msh,
// 15,856 triangles): the FSI2-like swing (tip deflection 0.08 sin(2 pi k /
// 40)), one step at a time, warm-started (the service's step), against a
// cold alignment of the same frames, and the curve network's own cost (the
// junction and boundary search each step does before it solves).
// Counters: worst minimum quality, steps not aligned, slivers warned of.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>

#include "geometry/curve_network.hpp"
#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/io/mesh_io.hpp"

namespace {

const ralign::Mesh& channel() {
  static const ralign::Mesh m =
      ralign::io::read_mesh(std::string(RALIGN_SOURCE_DIR) + "/examples/meshes/turek_hron.msh")
          .mesh;
  return m;
}

std::vector<ralign::CurveSpec> frame(int k) {
  return {ralign::turek_hron_flag(ralign::turek_hron_deflection(k))};
}

void warm_step(benchmark::State& state) {
  ralign::Aligner aligner(channel());
  aligner.align(frame(0));
  int k = 1, failed = 0, slivers = 0;
  double worst = 1;
  for (auto _ : state) {
    const ralign::AlignReport r = aligner.advance(frame(k));
    worst = std::min(worst, r.quality_after.min);
    failed += r.status != ralign::AlignStatus::Aligned;
    slivers += !r.warnings.empty();
    k = k % 80 + 1;
  }
  state.counters["worst_min_q"] = worst;
  state.counters["not_aligned"] = failed;
  state.counters["with_slivers"] = slivers;
}

void cold_step(benchmark::State& state) {
  ralign::Aligner aligner(channel());
  int k = 1, failed = 0;
  double worst = 1;
  for (auto _ : state) {
    const ralign::Alignment a = aligner.solve(frame(k), ralign::Start::Cold);
    worst = std::min(worst, a.report.quality_after.min);
    failed += a.report.status != ralign::AlignStatus::Aligned;
    k = k % 80 + 1;
  }
  state.counters["worst_min_q"] = worst;
  state.counters["not_aligned"] = failed;
}

void connect_curves(benchmark::State& state) {
  const ralign::ReferenceMesh ref(channel());
  int k = 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ralign::connect_curves(frame(k), ref, true, {}));
    k = k % 80 + 1;
  }
}

}  // namespace

BENCHMARK(warm_step)->Unit(benchmark::kMillisecond)->Iterations(160);
BENCHMARK(cold_step)->Unit(benchmark::kMillisecond)->Iterations(40);
BENCHMARK(connect_curves)->Unit(benchmark::kMillisecond)->Iterations(160);
BENCHMARK_MAIN();
