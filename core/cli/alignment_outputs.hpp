// Writing what an alignment produced: the mesh with its fields, the JSON
// report and the SVG picture. Shared by `ralign align` and `ralign demo`.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "ralign/aligner.hpp"
#include "ralign/types.hpp"

namespace ralign::cli {

struct OutputPaths {
  std::string mesh, report, picture;  // empty: not written
  std::optional<Box2> zoom;           // zoom panel of the picture
  std::string title;                  // caption of the picture
};

// reference: the aligner's reference mesh. The mesh is written unless the
// alignment was rejected (no untangled mesh). `extra` is merged into the
// top level of the report (inputs, options). Throws what io::write_mesh and
// the file writers throw.
void write_alignment_outputs(const Mesh& reference, const Alignment& a, const OutputPaths& paths,
                             const nlohmann::json& extra = nlohmann::json::object());

}  // namespace ralign::cli
