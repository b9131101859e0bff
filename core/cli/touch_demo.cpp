// ralign demo, second part: curves that touch, on the project's own meshes
// (examples/meshes, made with Gmsh): the Turek-Hron flag on its cylinder,
// at rest and bending like the benchmark's FSI2 mode, and T, X and Y
// meetings of curves on an unstructured mesh of the unit square.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "alignment_outputs.hpp"
#include "commands.hpp"
#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/io/curve_json.hpp"
#include "ralign/io/mesh_io.hpp"
#include "svg_picture.hpp"

namespace ralign::cli {
namespace {

namespace fs = std::filesystem;

// The folders the meshes are looked for in: --data-dir, the installed data
// folder, the source tree's examples/meshes.
std::string find_mesh(const DemoArgs& args, const std::string& name) {
  std::vector<std::string> dirs;
  if (!args.data_dir.empty()) dirs.push_back(args.data_dir);
  dirs.push_back(RALIGN_INSTALLED_DATA_DIR);
  dirs.push_back(RALIGN_SOURCE_DATA_DIR);
  for (const std::string& d : dirs)
    if (fs::exists(fs::path(d) / name)) return (fs::path(d) / name).string();
  return "";
}

CurveSpec open_curve(const std::string& id, std::vector<Vec2> points) {
  CurveSpec c;
  c.id = id;
  c.points = std::move(points);
  return c;
}

CurveSpec ring() {
  CurveSpec c;
  c.id = "ring";
  c.closed = true;
  for (int k = 0; k < 24; ++k) {
    const double a = 0.3 + 2 * M_PI * k / 24;
    c.points.push_back(Vec2(0.5, 0.5) + 0.25 * Vec2(std::cos(a), std::sin(a)));
  }
  return c;
}

std::vector<CurveSpec> y_arms() {
  std::vector<CurveSpec> arms;
  const Vec2 o(0.52, 0.47);
  for (int k = 0; k < 3; ++k) {
    const double a = 0.4 + 2 * M_PI * k / 3;
    const Vec2 u(std::cos(a), std::sin(a)), w(-u.y(), u.x());
    arms.push_back(
        open_curve("arm" + std::to_string(k), {o, o + 0.2 * u + 0.02 * w, o + 0.35 * u}));
  }
  return arms;
}

void print_row(const std::string& name, int triangles, const AlignReport& r, double ref_min) {
  double coverage = r.curves.empty() ? 0 : 1;
  for (const CurveReport& c : r.curves) coverage = std::min(coverage, c.coverage);
  std::printf("%-24s %6d %-10s %8.4f  %.3f > %.3f  %8d %6d %8.1f\n", name.c_str(), triangles,
              to_string(r.status), coverage, ref_min, r.quality_after.min, r.meetings,
              static_cast<int>(r.warnings.size()), r.seconds * 1e3);
}

bool run_case(const DemoArgs& args, const std::string& name, const Mesh& mesh,
              const std::vector<CurveSpec>& curves) {
  Aligner aligner(mesh);
  const Alignment a = aligner.solve(curves, Start::Cold);
  const std::string base = (fs::path(args.out_dir) / name).string();
  write_alignment_outputs(
      aligner.reference(), a,
      {base + ".vtu", base + ".json", base + ".svg", curves_box(a.state.curves, 0.08), name},
      {{"case", name}});
  print_row(name, mesh.num_triangles(), a.report, aligner.reference_min_quality());
  if (a.report.status != AlignStatus::Aligned) spdlog::error("{}: {}", name, a.report.message);
  return a.report.status == AlignStatus::Aligned;
}

// The FSI2-like swing, two periods, warm-started step after step; the frames
// are written as a .jsonl for `ralign track` and `ralign-client track`.
bool run_swing(const DemoArgs& args, const Mesh& mesh) {
  std::ofstream jsonl(fs::path(args.out_dir) / "turek_hron_fsi2.jsonl");
  Aligner aligner(mesh);
  int aligned = 0, steps = 0;
  double worst = 1, warm_ms = 0;
  for (int k = 0; k <= 80; ++k, ++steps) {
    CurveDocument doc;
    doc.curves = {turek_hron_flag(turek_hron_deflection(k))};
    doc.step = k;
    doc.time = 0.01 * k;
    jsonl << io::to_json(doc) << '\n';
    const AlignReport r = k == 0 ? aligner.align(doc.curves) : aligner.advance(doc.curves);
    aligned += r.status == AlignStatus::Aligned;
    worst = std::min(worst, r.quality_after.min);
    if (k > 0) warm_ms += r.seconds * 1e3;
  }
  std::printf("%-24s %6d %d/%d aligned, worst min q %.3f, %.1f ms a warm step\n",
              "turek_hron_fsi2 (swing)", mesh.num_triangles(), aligned, steps, worst,
              warm_ms / (steps - 1));
  return aligned == steps;
}

}  // namespace

int run_touch_demo(const DemoArgs& args) {
  const std::string th = find_mesh(args, "turek_hron.msh"), sq = find_mesh(args, "square.msh");
  if (th.empty() || sq.empty()) {
    std::printf(
        "\ncurves that touch: skipped, turek_hron.msh and square.msh not found "
        "(--data-dir)\n");
    return 0;
  }
  std::printf("\nCurves that touch (%s):\n", fs::path(th).parent_path().c_str());
  std::printf("%-24s %6s %-10s %8s  %13s  %8s %6s %8s\n", "case", "tris", "status", "coverage",
              "min q ref>end", "meetings", "slivers", "ms");
  const Mesh channel = io::read_mesh(th).mesh, square = io::read_mesh(sq).mesh;
  bool ok = run_case(args, "turek_hron_at_rest", channel, {turek_hron_flag(0)});
  ok = run_case(args, "turek_hron_deflected", channel, {turek_hron_flag(0.08)}) && ok;
  ok = run_case(args, "junction_T", square,
                {ring(), open_curve("stem", {{0.5, 0.05}, {0.47, 0.15}, {0.5, 0.25}})}) &&
       ok;
  ok = run_case(args, "junction_X", square,
                {ring(), open_curve("line", {{0.1, 0.42}, {0.5, 0.47}, {0.9, 0.55}})}) &&
       ok;
  ok = run_case(args, "junction_Y", square, y_arms()) && ok;
  ok = run_swing(args, channel) && ok;
  return ok ? 0 : 1;
}

}  // namespace ralign::cli
