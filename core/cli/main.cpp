// ralign: align a plane triangle mesh with interior curves (projecting/
// smoothing). This file only wires the command line; the subcommands live in
// align_command.cpp, track_command.cpp, quality_command.cpp and demo_command.cpp.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "alignment_flags.hpp"
#include "commands.hpp"
#include "ralign/allocator.hpp"
#include "ralign/errors.hpp"

namespace {

constexpr int kBadInput = 2, kFailure = 3;

using ralign::cli::add_alignment_options;

void add_align(CLI::App& app, ralign::cli::AlignArgs& a) {
  CLI::App* cmd = app.add_subcommand(
      "align",
      "Align a triangle mesh with the curves of a curve document, or a tetrahedral mesh with "
      "the surfaces of a surface document");
  cmd->add_option("--mesh", a.mesh, "Input mesh (.msh, .vtk, .vtu; triangles also .obj, .off)")
      ->required();
  CLI::Option* curves = cmd->add_option("--curves", a.curves, "Curve document (JSON)");
  CLI::Option* surfaces = cmd->add_option(
      "--surfaces", a.surfaces,
      "Surface document (JSON), or one surface file (.stl, .obj, .off, .msh, .vtk, .vtu)");
  curves->excludes(surfaces);
  cmd->add_option("--out", a.out,
                  "Aligned mesh, format by extension (.vtu, .vtk, .msh, .obj, .off)")
      ->required();
  cmd->add_option("--report", a.report, "JSON report of the alignment");
  cmd->add_option("--picture", a.picture, "SVG picture of the aligned mesh");
  cmd->add_option("--zoom", a.zoom, "Zoom box of the picture: X0 Y0 X1 Y1")->expected(4);
  cmd->add_option("--cut", a.cut,
                  "The cut plane of a tetrahedral mesh's picture: X Y Z NX NY NZ (default: "
                  "z through the mesh's centre)")
      ->expected(6);
  add_alignment_options(cmd, a.options);
}

void add_track(CLI::App& app, ralign::cli::TrackArgs& a) {
  CLI::App* cmd = app.add_subcommand(
      "track", "Align a stream of curve documents (.jsonl, a time step a line), warm-started");
  cmd->add_option("--mesh", a.mesh, "Reference mesh (.msh, .vtk, .vtu, .obj, .off)")->required();
  cmd->add_option("--frames", a.frames, "Curve documents, one a line (.jsonl)")->required();
  cmd->add_option("--out-dir", a.out_dir, "Where step_NNNN.vtu go (none are written without it)");
  cmd->add_option("--report", a.report, "JSON reports of every step");
  add_alignment_options(cmd, a.options);
}

void add_quality(CLI::App& app, ralign::cli::QualityArgs& a) {
  CLI::App* cmd = app.add_subcommand("quality", "Quality summary of a mesh file");
  cmd->add_option("mesh", a.mesh, "Mesh file")->required();
  cmd->add_option("--reference", a.reference,
                  "The mesh it was aligned from: a triangle is inverted when turned against the "
                  "reference's (on a surface; without it none counts as inverted there)");
  cmd->add_flag("--json", a.json, "Print JSON instead of text");
}

void add_demo(CLI::App& app, ralign::cli::DemoArgs& a) {
  CLI::App* cmd =
      app.add_subcommand("demo", "The paper's NACA0012 case at 0 and 30 degrees, in memory");
  cmd->add_option("--out-dir", a.out_dir, "Output folder")->capture_default_str();
  cmd->add_flag("--surface", a.surface,
                "Curves on surfaces instead: a terrain with contour curves, a sphere cap");
  CLI::Option* tets = cmd->add_flag(
      "--tets", a.tets, "Tetrahedral meshes instead: a sphere, two spheres, a torus in a cube");
  tets->excludes(cmd->get_option("--surface"));
  cmd->add_option("--data-dir", a.data_dir,
                  "Where turek_hron.msh and square.msh are (default: installed, or the sources')");
}

void set_up_logging(const std::string& level) {
  auto logger = spdlog::stderr_color_mt("ralign");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%l] %v");
  spdlog::set_level(spdlog::level::from_str(level));
}

int run(int argc, char** argv) {
  CLI::App app{"ralign: align a plane triangle mesh with interior curves"};
  app.require_subcommand(1);
  app.fallthrough();
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "Log level on stderr")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
  ralign::cli::AlignArgs align_args;
  ralign::cli::TrackArgs track_args;
  ralign::cli::QualityArgs quality_args;
  ralign::cli::DemoArgs demo_args;
  add_align(app, align_args);
  add_track(app, track_args);
  add_quality(app, quality_args);
  add_demo(app, demo_args);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help or the usage error
    return code == 0 ? 0 : kBadInput;
  }
  set_up_logging(log_level);
  try {
    if (app.got_subcommand("align")) return ralign::cli::run_align(align_args);
    if (app.got_subcommand("track")) return ralign::cli::run_track(track_args);
    if (app.got_subcommand("quality")) return ralign::cli::run_quality(quality_args);
    return ralign::cli::run_demo(demo_args);
  } catch (const ralign::InputError& e) {
    std::cerr << "ralign: error: " << e.what() << '\n';
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "ralign: failed: " << e.what() << '\n';
    return kFailure;
  }
}

}  // namespace

int main(int argc, char** argv) {
  ralign::keep_step_buffers_on_heap();  // as ralign-server: a track's steps reuse their buffers
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // e.g. the logger cannot be set up
    std::cerr << "ralign: failed: " << e.what() << '\n';
    return kFailure;
  }
}
