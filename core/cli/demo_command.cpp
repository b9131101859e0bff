// ralign demo: the paper's first application (section 5), built in memory:
// the NACA0012 profile in the uniform 8,364-triangle grid at 0 and 30
// degrees, in the paper's set-up (smooth spline, leading and trailing edges
// prescribed) and with a sharp trailing edge. Writes a mesh, a report and a
// picture a case and prints the figures next to the paper's.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "align_tets.hpp"
#include "alignment_outputs.hpp"
#include "commands.hpp"
#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"
#include "svg_picture.hpp"

namespace ralign::cli {
namespace {

struct DemoCase {
  double aoa;
  bool sharp;
  // The paper's figures (section 5), for its own (smooth) set-up only.
  double paper_min, paper_mean;
  int paper_iterations;
};

constexpr DemoCase kCases[] = {
    {0, false, 0.357, 0.875, 4},
    {30, false, 0.513, 0.875, 4},
    {0, true, -1, -1, -1},
    {30, true, -1, -1, -1},
};

std::string case_name(const DemoCase& c) {
  return "naca0012_aoa" + std::to_string(static_cast<int>(c.aoa)) + (c.sharp ? "_sharp" : "");
}

double min_coverage(const AlignReport& r) {
  double m = r.curves.empty() ? 0.0 : 1.0;
  for (const CurveReport& c : r.curves) m = std::min(m, c.coverage);
  return m;
}

std::string paper_column(const DemoCase& c) {
  if (c.paper_iterations < 0) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f  %.3f  %d", c.paper_min, c.paper_mean, c.paper_iterations);
  return buf;
}

void print_row(const DemoCase& c, const AlignReport& r) {
  std::printf("%-22s %-10s %8.4f %7.3f %7.3f %3d/%-3d %6d %8.1f   %s\n", case_name(c).c_str(),
              to_string(r.status), min_coverage(r), r.quality_after.min, r.quality_after.mean,
              r.iterations_to_cover, r.iterations, r.quality_after.inverted, r.seconds * 1e3,
              paper_column(c).c_str());
}

struct SurfaceCase {
  std::string name;
  Mesh mesh;
  std::vector<CurveSpec> curves;
};

// Section 4.4: a terrain with contour-like curves (closed, open, cornered)
// and a sphere with a curve on its upper cap, in the plane z = 0.
int run_surface_demo(const DemoArgs& args) {
  std::vector<SurfaceCase> cases;
  cases.push_back({"terrain_contour", terrain_mesh(), {terrain_curves()[0]}});
  cases.push_back({"terrain_all", terrain_mesh(), terrain_curves()});
  cases.push_back({"sphere_cap", sphere_mesh(4), {sphere_cap_curve()}});
  std::printf("%-18s %6s %-10s %8s %15s %15s %4s %6s %8s\n", "case", "tris", "status", "coverage",
              "min q start>end", "mean start>end", "iter", "flip", "ms");
  bool all_aligned = true;
  for (const SurfaceCase& c : cases) {
    Aligner aligner(c.mesh);
    const Alignment a = aligner.solve(c.curves, Start::Cold);
    const std::string base = (std::filesystem::path(args.out_dir) / c.name).string();
    OutputPaths paths{base + ".vtu", base + ".json", base + ".svg",
                      curves_box(a.state.curves, 0.08), c.name};
    write_alignment_outputs(aligner.reference(), a, paths, {{"case", c.name}});
    const AlignReport& r = a.report;
    std::printf("%-18s %6d %-10s %8.4f   %.3f > %.3f   %.4f > %.4f %4d %6d %8.1f\n", c.name.c_str(),
                c.mesh.num_triangles(), to_string(r.status), min_coverage(r), r.quality_before.min,
                r.quality_after.min, r.quality_before.mean, r.quality_after.mean, r.iterations,
                r.quality_after.inverted, r.seconds * 1e3);
    if (r.status != AlignStatus::Aligned) {
      all_aligned = false;
      spdlog::error("{}: {}", c.name, r.message);
    }
  }
  std::printf("\nwrote terrain_contour, terrain_all, sphere_cap .{vtu,json,svg} in %s\n",
              args.out_dir.c_str());
  return all_aligned ? 0 : 1;
}

}  // namespace

int run_demo(const DemoArgs& args) {
  std::filesystem::create_directories(args.out_dir);
  if (args.surface) return run_surface_demo(args);
  if (args.tets) return run_tet_demo(args);
  const Mesh grid = naca0012_grid();
  std::printf("NACA0012 in the uniform grid: %d nodes, %d triangles, quality 0.866 everywhere\n\n",
              grid.num_nodes(), grid.num_triangles());
  std::printf("%-22s %-10s %8s %7s %7s %7s %6s %8s   %s\n", "case", "status", "coverage", "min q",
              "mean q", "cover/iter", "invert", "ms", "paper: min  mean  iter");
  bool all_aligned = true;
  for (const DemoCase& c : kCases) {
    Aligner aligner(grid);
    const Alignment a = aligner.solve({naca0012_curve(c.aoa, c.sharp)}, Start::Cold);
    const std::string base = (std::filesystem::path(args.out_dir) / case_name(c)).string();
    OutputPaths paths{base + ".vtu", base + ".json", base + ".svg",
                      curves_box(a.state.curves, 0.08), case_name(c)};
    write_alignment_outputs(aligner.reference(), a, paths,
                            {{"case", {{"angle_of_attack", c.aoa}, {"sharp", c.sharp}}}});
    print_row(c, a.report);
    if (a.report.status != AlignStatus::Aligned) {
      all_aligned = false;
      spdlog::error("{}: {}", case_name(c), a.report.message);
    }
  }
  std::printf("\nwrote naca0012_aoa{0,30}[_sharp].{vtu,json,svg} in %s\n", args.out_dir.c_str());
  const int touching = run_touch_demo(args);
  return all_aligned && touching == 0 ? 0 : 1;
}

}  // namespace ralign::cli
