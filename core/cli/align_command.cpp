// ralign align: read a mesh and a curve document, align, write the results
// (a tetrahedral mesh and its surfaces: align_tets.cpp).
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include "align_tets.hpp"
#include "alignment_outputs.hpp"
#include "commands.hpp"
#include "ralign/aligner.hpp"
#include "ralign/errors.hpp"
#include "ralign/io/curve_json.hpp"
#include "ralign/io/mesh_io.hpp"
#include "report_json.hpp"
#include "text_summary.hpp"

namespace ralign::cli {
namespace {

io::ReadResult read_input_mesh(io::ReadResult in, const std::string& path) {
  for (const std::string& w : in.warnings) spdlog::warn("{}", w);
  spdlog::info("read {}: {} nodes, {} triangles", path, in.mesh.num_nodes(),
               in.mesh.num_triangles());
  if (in.flipped > 0)
    spdlog::info(
        "{}: {} triangles given the other way round: aligned oriented, written back in "
        "the vertex order given",
        path, in.flipped);
  return in;
}

nlohmann::json inputs_json(const AlignArgs& args, const Mesh& mesh) {
  return {{"input",
           {{"mesh", args.mesh},
            {"curves", args.curves},
            {"nodes", mesh.num_nodes()},
            {"triangles", mesh.num_triangles()}}},
          {"output", args.out},
          {"options", options_json(args.options)}};
}

}  // namespace

int run_align(const AlignArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  validate(args.options);
  if (args.curves.empty() && args.surfaces.empty())
    throw InputError(
        "give --curves (a triangle mesh's curve document) or --surfaces (a "
        "tetrahedral mesh's surfaces)");
  io::format_from_path(args.out);  // an unknown output format is bad input: fail before aligning
  io::AnyReadResult any = io::read_any_mesh(args.mesh);
  if (auto* volume = std::get_if<io::VolumeReadResult>(&any)) {
    for (const std::string& w : volume->warnings) spdlog::warn("{}", w);
    return run_align_tets(args, *volume);
  }
  if (args.curves.empty())
    throw InputError(args.mesh + " is a triangle mesh: it is aligned to curves (--curves)" +
                     (args.surfaces.empty() ? "" : ", not surfaces"));
  const io::ReadResult in = read_input_mesh(std::move(std::get<io::ReadResult>(any)), args.mesh);
  const CurveDocument doc = io::read_curve_document(args.curves);
  spdlog::info("read {}: {} curves", args.curves, doc.curves.size());

  Aligner aligner(in.mesh, args.options);
  const Alignment a = aligner.solve(doc.curves, Start::Cold);

  OutputPaths paths{args.out, args.report, args.picture, std::nullopt, args.mesh, &in.extras};
  if (args.zoom.size() == 4) {
    const std::vector<double>& z = args.zoom;
    Box2 box;
    box.extend({z[0], z[1]});
    box.extend({z[2], z[3]});
    paths.zoom = box;
  }
  write_alignment_outputs(aligner.reference(), a, paths, inputs_json(args, in.mesh));

  std::cout << align_summary(a.report);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "total time with file input/output: " << std::lround(total * 1e3) << " ms\n";
  if (a.report.status == AlignStatus::Rejected)
    std::cerr << "ralign: alignment rejected, no mesh written: " << a.report.message << '\n';
  return a.report.status == AlignStatus::Aligned ? 0 : 1;
}

}  // namespace ralign::cli
