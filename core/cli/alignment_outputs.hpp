// Writing what an alignment produced: the mesh with its fields, the JSON
// report and the SVG picture. Shared by `ralign align` and `ralign demo`.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "ralign/aligner.hpp"
#include "ralign/io/mesh_io.hpp"
#include "ralign/types.hpp"

namespace ralign::cli {

struct OutputPaths {
  std::string mesh, report, picture;  // empty: not written
  std::optional<Box2> zoom;           // zoom panel of the picture
  std::string title;                  // caption of the picture
  // What the input mesh file held besides the mesh (physical groups,
  // boundary elements, tags, point and cell data, the triangles' given
  // vertex order): written back with the mesh. Null: none.
  const io::MeshExtras* input = nullptr;
};

// Writes the mesh with the input's extras (null: none), after logging as
// warnings what the format cannot keep of them.
void write_mesh_with_input(const std::string& path, const Mesh& mesh, const io::MeshFields& fields,
                           const io::MeshExtras* input);

// reference: the aligner's reference mesh. The mesh is written unless the
// alignment was rejected (no untangled mesh), with paths.input's extras.
// `extra` is merged into the top level of the report (inputs, options).
// Throws what io::write_mesh and the file writers throw.
void write_alignment_outputs(const Mesh& reference, const Alignment& a, const OutputPaths& paths,
                             const nlohmann::json& extra = nlohmann::json::object());

}  // namespace ralign::cli
