// ralign align on a tetrahedral mesh: the surfaces of a surface document
// (or one surface file), aligned, and the results written as for a
// triangle mesh: the mesh with its fields and the input's extras, the JSON
// report, and a picture of a plane cut through the mesh.
#include "align_tets.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

#include "alignment_outputs.hpp"
#include "ralign/errors.hpp"
#include "ralign/io/surface_json.hpp"
#include "ralign/tet_aligner.hpp"
#include "report_json.hpp"
#include "svg_cut_picture.hpp"

namespace ralign::cli {
namespace {

io::MeshFields tet_fields(const TetMesh& reference, const AlignmentState& state) {
  const std::size_t nv = reference.nodes.size();
  std::vector<double> surface(nv, -1), role(nv), dx(nv), dy(nv), dz(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    if (is_curve_role(state.role[v])) surface[v] = state.place[v].curve;
    role[v] = static_cast<double>(state.role[v]);
    const Vec3 d = state.positions[v] - reference.nodes[v];
    dx[v] = d.x(), dy[v] = d.y(), dz[v] = d.z();
  }
  io::MeshFields f;
  f.point_data = {{"on_surface", std::move(surface)},
                  {"role", std::move(role)},
                  {"displacement_x", std::move(dx)},
                  {"displacement_y", std::move(dy)},
                  {"displacement_z", std::move(dz)}};
  f.cell_data = {{"quality", state.triangle_quality}};
  return f;
}

CutPlane cut_of(const AlignArgs& args, const TetMesh& mesh) {
  CutPlane plane;
  Box3 box;
  for (const Vec3& x : mesh.nodes) box.extend(x);
  plane.origin = box.centre();
  if (args.cut.size() == 6) {
    plane.origin = Vec3(args.cut[0], args.cut[1], args.cut[2]);
    plane.normal = Vec3(args.cut[3], args.cut[4], args.cut[5]);
  }
  return plane;
}

std::string summary(const AlignReport& r) {
  std::ostringstream s;
  s << "status: " << to_string(r.status) << (r.message.empty() ? "" : " (" + r.message + ")")
    << "\n";
  for (const SurfaceReport& x : r.surfaces)
    s << "surface '" << x.id << "': " << x.faces << " mesh faces, " << x.nodes_on_surface
      << " nodes on it, coverage " << x.coverage << ", " << x.crossing_tets
      << " tetrahedra crossing, " << x.flat_tets << " flat on it, "
      << (x.watertight ? "watertight" : "not watertight") << " (Euler characteristic " << x.euler
      << " of " << x.expected_euler << ")\n";
  s << "quality: min " << r.quality_before.min << " -> " << r.quality_after.min << ", mean "
    << r.quality_before.mean << " -> " << r.quality_after.mean << ", " << r.quality_after.inverted
    << " inverted\n";
  s << r.iterations << " sweeps, " << r.nodes_moved << " nodes moved, "
    << std::lround(r.seconds * 1e3) << " ms\n";
  return s.str();
}

}  // namespace

int run_align_tets(const AlignArgs& args, const io::VolumeReadResult& in) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!args.curves.empty())
    throw InputError(args.mesh +
                     " is a tetrahedral mesh: it is aligned to surfaces (--surfaces), "
                     "not curves");
  std::vector<std::string> warnings;
  const SurfaceDocument doc = io::read_surface_document(args.surfaces, &warnings);
  for (const std::string& w : warnings) spdlog::warn("{}", w);
  spdlog::info("read {}: {} nodes, {} tetrahedra; {}: {} surfaces", args.mesh, in.mesh.num_nodes(),
               in.mesh.num_tets(), args.surfaces, doc.surfaces.size());

  TetAligner aligner(in.mesh, args.options);
  const Alignment a = aligner.solve(doc.surfaces);
  const AlignReport& r = a.report;
  if (r.status != AlignStatus::Rejected) {
    TetMesh out = aligner.reference();
    out.nodes = a.state.positions;
    const io::MeshFields fields = tet_fields(aligner.reference(), a.state);
    for (const std::string& w :
         io::unwritten_extras(in.extras, io::format_from_path(args.out), fields))
      spdlog::warn("{}: {}", args.out, w);
    io::write_mesh(args.out, out, fields, in.extras);
  }
  if (!args.report.empty()) {
    nlohmann::json j = report_json(r);
    j["input"] = {{"mesh", args.mesh},
                  {"surfaces", args.surfaces},
                  {"nodes", in.mesh.num_nodes()},
                  {"tetrahedra", in.mesh.num_tets()}};
    j["output"] = args.out;
    j["options"] = options_json(args.options);
    write_json_file(args.report, j);
  }
  if (!args.picture.empty()) {
    TetMesh shown = aligner.reference();
    shown.nodes = a.state.positions;
    std::vector<CutSurface> surfaces;
    for (const SurfaceSpec& s : doc.surfaces) surfaces.push_back({s.id, s.triangulation});
    write_cut_svg_file(args.picture, {shown, a.state.triangle_quality, surfaces,
                                      cut_of(args, shown), "ralign align " + args.mesh});
  }
  std::cout << summary(r);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "total time with file input/output: " << std::lround(total * 1e3) << " ms\n";
  if (r.status == AlignStatus::Rejected)
    std::cerr << "ralign: alignment rejected, no mesh written: " << r.message << '\n';
  return r.status == AlignStatus::Aligned ? 0 : 1;
}

}  // namespace ralign::cli
