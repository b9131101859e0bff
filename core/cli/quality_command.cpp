// ralign quality: the quality summary of a mesh file.
#include <spdlog/spdlog.h>

#include <iostream>

#include "commands.hpp"
#include "ralign/errors.hpp"
#include "ralign/io/mesh_io.hpp"
#include "ralign/quality.hpp"
#include "report_json.hpp"
#include "text_summary.hpp"

namespace ralign::cli {

int run_quality(const QualityArgs& args) {
  const io::ReadResult in = io::read_mesh(args.mesh);
  for (const std::string& w : in.warnings) spdlog::warn("{}", w);
  // Measured on the mesh: in its plane, or on the surface (each triangle in
  // its own plane, against the reference's normals when one is given).
  QualitySummary q;
  if (args.reference.empty()) {
    q = summarize_quality(in.mesh);
  } else {
    const io::ReadResult ref = io::read_mesh(args.reference);
    if (ref.mesh.triangles != in.mesh.triangles)
      throw InputError(args.reference + ": not the mesh " + args.mesh +
                       " was aligned from (other triangles)");
    q = summarize_quality(mesh_qualities(in.mesh, ref.mesh));
  }
  if (args.json) {
    nlohmann::json j = {{"mesh", args.mesh},
                        {"nodes", in.mesh.num_nodes()},
                        {"triangles", in.mesh.num_triangles()},
                        {"flipped", in.flipped},
                        {"quality", quality_json(q)}};
    std::cout << j.dump(2) << '\n';
    return 0;
  }
  std::cout << args.mesh << ": " << in.mesh.num_nodes() << " nodes, " << in.mesh.num_triangles()
            << " triangles\n"
            << "quality (mean ratio): " << quality_line(q) << '\n'
            << histogram_chart(q);
  if (in.flipped > 0)
    std::cout << in.flipped << " triangles re-oriented for consistency when reading\n";
  return 0;
}

}  // namespace ralign::cli
