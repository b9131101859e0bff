// Cold 3-D alignment, one thread: a sphere of radius 0.3 (an icosphere of
// 642 vertices) at the centre of the unit cube, in the demo's cube of six
// tetrahedra a cell with its inner nodes jittered, at about 100 k and 1 M
// tetrahedra. RALIGN_TET_MESH names a mesh file to use instead (for
// example the Gmsh cubes of make_tet_cases.py --bench), with the same
// sphere. Counters: the figures of the result, and bytes_per_tet, the
// process's peak resident memory (VmHWM) over what it held before the
// aligner was made, per tetrahedron (meaningful for the largest case run,
// which sets the peak).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "ralign/io/volume_mesh_io.hpp"
#include "ralign/tet_aligner.hpp"
#include "ralign/tet_demo_cases.hpp"

namespace {

double status_kib(const std::string& key) {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind(key + ":", 0) == 0) return std::stod(line.substr(key.size() + 1));
  return 0;
}

void align(benchmark::State& state, const ralign::TetMesh& mesh) {
  const double before = status_kib("VmRSS");
  const std::vector<ralign::SurfaceSpec> surfaces = {
      ralign::sphere_surface("sphere", ralign::Vec3(0.5, 0.5, 0.5), 0.3, 3)};
  ralign::AlignReport last;
  {
    ralign::TetAligner aligner(mesh);
    for (auto _ : state) last = aligner.solve(surfaces).report;
  }
  state.counters["tets"] = mesh.num_tets();
  state.counters["aligned"] = last.status == ralign::AlignStatus::Aligned;
  state.counters["coverage"] = last.surfaces[0].coverage;
  state.counters["inverted"] = last.quality_after.inverted;
  state.counters["min_q"] = last.quality_after.min;
  state.counters["mean_q"] = last.quality_after.mean;
  state.counters["start_min_q"] = last.quality_before.min;
  state.counters["start_mean_q"] = last.quality_before.mean;
  state.counters["bytes_per_tet"] = (status_kib("VmHWM") - before) * 1024.0 / mesh.num_tets();
}

void cube(benchmark::State& state) { align(state, ralign::cube_tet_mesh(state.range(0))); }

void from_file(benchmark::State& state) {
  align(state, ralign::io::read_volume_mesh(std::getenv("RALIGN_TET_MESH")).mesh);
}

}  // namespace

// 6 n^3 tetrahedra: 105,456 and 1,053,696.
BENCHMARK(cube)->Arg(26)->Arg(56)->Unit(benchmark::kMillisecond)->Iterations(1);

int main(int argc, char** argv) {
  if (std::getenv("RALIGN_TET_MESH"))
    benchmark::RegisterBenchmark("file", from_file)->Unit(benchmark::kMillisecond)->Iterations(1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
