// ralign demo --tets: tetrahedral meshes aligned to interior surfaces, in
// memory. The unit cube in cells of six tetrahedra with its inner nodes
// jittered, so that it conforms to nothing, and closed surfaces given as
// coarse triangulations: a sphere, two spheres about one and a half cells
// apart, a torus. Writes a mesh, a report and a cut-plane picture a case
// and prints a line of figures each, as the NACA0012 demo does.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "align_tets.hpp"
#include "ralign/io/mesh_io.hpp"
#include "ralign/tet_demo_cases.hpp"
#include "report_json.hpp"

namespace ralign::cli {
namespace {

struct TetCase {
  std::string name;
  std::vector<SurfaceSpec> surfaces;
};

constexpr int kCells = 16;  // 24,576 tetrahedra, h = 1/16

std::vector<TetCase> tet_cases() {
  const Vec3 c(0.5, 0.5, 0.5);
  return {
      {"sphere", {sphere_surface("sphere", c, 0.3)}},
      {"two_spheres",
       {sphere_surface("left", Vec3(0.3, 0.5, 0.5), 0.15),
        sphere_surface("right", Vec3(0.3 + 0.3 + 1.5 / kCells, 0.5, 0.5), 0.15)}},
      {"torus", {torus_surface("torus", c, 0.25, 0.1)}},
  };
}

double min_coverage(const AlignReport& r) {
  double m = r.surfaces.empty() ? 0.0 : 1.0;
  for (const SurfaceReport& s : r.surfaces) m = std::min(m, s.coverage);
  return m;
}

}  // namespace

int run_tet_demo(const DemoArgs& args) {
  const TetMesh cube = cube_tet_mesh(kCells);
  std::printf("the unit cube: %d nodes, %d tetrahedra in %d^3 cells, inner nodes jittered\n\n",
              cube.num_nodes(), cube.num_tets(), kCells);
  std::printf("%-12s %-10s %8s %15s %15s %6s %6s %8s\n", "case", "status", "coverage",
              "min q start>end", "mean start>end", "sweeps", "invert", "ms");
  bool all_aligned = true;
  for (const TetCase& c : tet_cases()) {
    TetAligner aligner(cube);
    const Alignment a = aligner.solve(c.surfaces);
    const AlignReport& r = a.report;
    const std::string base = (std::filesystem::path(args.out_dir) / c.name).string();
    TetMesh out = aligner.reference();
    out.nodes = a.state.positions;
    io::write_mesh(base + ".vtu", out, tet_fields(aligner.reference(), a.state));
    nlohmann::json j = report_json(r);
    j["case"] = c.name;
    write_json_file(base + ".json", j);
    write_tet_picture(base + ".svg", aligner.reference(), a, c.surfaces, CutPlane{},
                      "ralign demo --tets: " + c.name);
    std::printf("%-12s %-10s %8.4f   %.3f > %.3f   %.4f > %.4f %6d %6d %8.1f\n", c.name.c_str(),
                to_string(r.status), min_coverage(r), r.quality_before.min, r.quality_after.min,
                r.quality_before.mean, r.quality_after.mean, r.iterations, r.quality_after.inverted,
                r.seconds * 1e3);
    if (r.status != AlignStatus::Aligned) {
      all_aligned = false;
      spdlog::error("{}: {}", c.name, r.message);
    }
  }
  std::printf(
      "\nwrote sphere, two_spheres, torus .{vtu,json,svg} in %s (the pictures: the cut "
      "z = 0.5)\n",
      args.out_dir.c_str());
  return all_aligned ? 0 : 1;
}

}  // namespace ralign::cli
