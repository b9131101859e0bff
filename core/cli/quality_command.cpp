// ralign quality: the quality summary of a mesh file.
#include <spdlog/spdlog.h>

#include <iostream>

#include "commands.hpp"
#include "ralign/io/mesh_io.hpp"
#include "ralign/quality.hpp"
#include "report_json.hpp"
#include "text_summary.hpp"

namespace ralign::cli {

int run_quality(const QualityArgs& args) {
  const io::ReadResult in = io::read_mesh(args.mesh);
  for (const std::string& w : in.warnings) spdlog::warn("{}", w);
  const QualitySummary q = summarize_quality(in.mesh);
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
