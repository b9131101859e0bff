// ralign align: read a mesh and a curve document, align, write the results.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <iostream>

#include "alignment_outputs.hpp"
#include "commands.hpp"
#include "ralign/aligner.hpp"
#include "ralign/io/curve_json.hpp"
#include "ralign/io/mesh_io.hpp"
#include "report_json.hpp"
#include "text_summary.hpp"

namespace ralign::cli {
namespace {

io::ReadResult read_input_mesh(const std::string& path) {
  io::ReadResult in = io::read_mesh(path);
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
  io::format_from_path(args.out);  // an unknown output format is bad input: fail before aligning
  const io::ReadResult in = read_input_mesh(args.mesh);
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
