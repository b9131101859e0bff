// Cold alignment of the paper's NACA0012 case (section 5) on the in-memory
// uniform grid (8,364 triangles), one thread: the paper's smooth set-up and
// the sharp trailing edge, at 0 and 30 degrees. Counters give the figures
// the paper reports (minimum and mean quality, iterations) next to the time.
#include <benchmark/benchmark.h>

#include <string>

#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"

namespace {

using ralign::AlignReport;

void set_counters(benchmark::State& state, const AlignReport& r) {
  double coverage = 1;
  for (const auto& c : r.curves) coverage = std::min(coverage, c.coverage);
  state.counters["aligned"] = r.status == ralign::AlignStatus::Aligned ? 1 : 0;
  state.counters["coverage"] = coverage;
  state.counters["min_q"] = r.quality_after.min;
  state.counters["mean_q"] = r.quality_after.mean;
  state.counters["iterations"] = r.iterations;
  state.counters["forced"] = r.forced_projections;
}

// solve(Cold) on a constructed aligner: projecting/smoothing from the reference mesh.
void align_cold(benchmark::State& state, double aoa, bool sharp) {
  ralign::Aligner aligner(ralign::naca0012_grid());
  const std::vector<ralign::CurveSpec> curves = {ralign::naca0012_curve(aoa, sharp)};
  AlignReport last;
  for (auto _ : state) {
    ralign::Alignment a = aligner.solve(curves, ralign::Start::Cold);
    benchmark::DoNotOptimize(a.state.positions.data());
    last = std::move(a.report);
  }
  set_counters(state, last);
}

// Everything a one-shot user pays: building the aligner (checks, topology,
// point locator) and aligning.
void construct_and_align(benchmark::State& state, double aoa, bool sharp) {
  const ralign::Mesh grid = ralign::naca0012_grid();
  const std::vector<ralign::CurveSpec> curves = {ralign::naca0012_curve(aoa, sharp)};
  AlignReport last;
  for (auto _ : state) {
    ralign::Aligner aligner(grid);
    last = aligner.align(curves);
    benchmark::DoNotOptimize(last.curves.data());
  }
  set_counters(state, last);
}

void register_all() {
  for (const bool sharp : {false, true}) {
    for (const double aoa : {0.0, 30.0}) {
      const std::string name =
          std::string("naca0012_aoa") + std::to_string(int(aoa)) + (sharp ? "_sharp" : "_smooth");
      benchmark::RegisterBenchmark(("align_cold/" + name).c_str(), align_cold, aoa, sharp)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("construct_and_align/" + name).c_str(), construct_and_align,
                                   aoa, sharp)
          ->Unit(benchmark::kMillisecond);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
