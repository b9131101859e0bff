#include "alignment_outputs.hpp"

#include <spdlog/spdlog.h>

#include "output_fields.hpp"
#include "ralign/io/mesh_io.hpp"
#include "report_json.hpp"
#include "svg_picture.hpp"

namespace ralign::cli {

void write_mesh_with_input(const std::string& path, const Mesh& mesh, const io::MeshFields& fields,
                           const io::MeshExtras* input) {
  static const io::MeshExtras kNone;
  const io::MeshExtras& extras = input ? *input : kNone;
  for (const std::string& note : io::unwritten_extras(extras, io::format_from_path(path), fields))
    spdlog::warn("{}: {}", path, note);
  io::write_mesh(path, mesh, fields, extras);
}

void write_alignment_outputs(const Mesh& reference, const Alignment& a, const OutputPaths& paths,
                             const nlohmann::json& extra) {
  const Mesh aligned = mesh_at(reference, a.state);
  if (!paths.mesh.empty()) {
    if (a.report.status == AlignStatus::Rejected) {
      spdlog::error("alignment rejected: {} not written", paths.mesh);
    } else {
      write_mesh_with_input(paths.mesh, aligned, output_fields(reference, a.state), paths.input);
      spdlog::debug("wrote {}", paths.mesh);
    }
  }
  if (!paths.report.empty()) {
    nlohmann::json j = report_json(a.report);
    j.update(extra);
    write_json_file(paths.report, j);
    spdlog::debug("wrote {}", paths.report);
  }
  if (!paths.picture.empty()) {
    const std::vector<int> on_curve = on_curve_index(a.state);
    write_svg_file(paths.picture, SvgScene{aligned, a.state.curves, on_curve, paths.title},
                   paths.zoom);
    spdlog::debug("wrote {}", paths.picture);
  }
}

}  // namespace ralign::cli
