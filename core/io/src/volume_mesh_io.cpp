// What every reader's tetrahedral mesh goes through before use, as
// mesh_io.cpp does for triangles: the tetrahedra taken out of the file's
// elements (the rest kept), check_tet_mesh, consistent orientation
// (recorded), the count of inverted tetrahedra.
#include "ralign/io/volume_mesh_io.hpp"

#include <algorithm>

#include "element_split.hpp"
#include "element_types.hpp"
#include "ralign/errors.hpp"
#include "read_common.hpp"
#include "text_scanner.hpp"
#include "write_common.hpp"

namespace ralign::io {

namespace {

// Why a file has no tetrahedra to read, in the words a user can act on.
std::string no_tetrahedra(const detail::RawMesh& raw, const std::string& source) {
  const long long triangles =
      std::count(raw.kind.begin(), raw.kind.end(), detail::ElementKind::Triangle);
  const bool second_order = std::count(raw.type.begin(), raw.type.end(),
                                       raw.extras.element_types == ElementTypes::Vtk ? 24 : 11) > 0;
  std::string why = source + ": no tetrahedra (Gmsh type 4, VTK type 10)";
  if (second_order)
    return why +
           "; second-order tetrahedra are not read: save a first-order mesh (Gmsh: "
           "Mesh.ElementOrder = 1)";
  if (triangles > 0)
    return why + ": a triangle mesh (" + detail::count_of(triangles, "triangle") +
           "), read it with read_mesh";
  return why;
}

TetMesh take_tets(detail::RawMesh& raw, const std::string& source,
                  std::vector<std::string>& warnings, std::vector<int>& lines) {
  if (!raw.has(detail::ElementKind::Tetrahedron)) throw MeshError(no_tetrahedra(raw, source));
  detail::MeshElements e = detail::split_elements(raw, detail::ElementKind::Tetrahedron, 4, source,
                                                  warnings, "tetrahedral mesh");
  TetMesh mesh;
  mesh.nodes = std::move(raw.nodes);
  mesh.tets.resize(e.lines.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t)
    std::copy_n(e.nodes.begin() + 4 * t, 4, mesh.tets[t].begin());
  lines = std::move(e.lines);
  return mesh;
}

VolumeReadResult finish(detail::RawMesh raw, std::vector<std::string> warnings,
                        const std::string& source) {
  std::vector<int> lines;
  TetMesh mesh = take_tets(raw, source, warnings, lines);
  std::vector<MeshIssue> issues = check_tet_mesh(mesh, 1);
  if (!issues.empty()) throw MeshError(detail::issue_message(source, issues.front(), lines));
  VolumeReadResult r;
  r.extras = std::move(raw.extras);
  r.extras.source = source;
  const std::vector<Tet> given = mesh.tets;
  r.flipped = orient_consistently(mesh);
  if (r.flipped > 0) detail::record_reoriented(given, mesh.tets, r.extras);
  r.inverted = count_inverted(mesh);
  if (r.inverted > 0) {
    warnings.push_back(source + ": " +
                       detail::count_of(r.inverted, "inverted tetrahedron", "inverted tetrahedra") +
                       " in the starting mesh; the untangler will repair them");
  }
  r.mesh = std::move(mesh);
  r.warnings = std::move(warnings);
  return r;
}

void refuse_triangle_formats(MeshFormat format, const std::string& source) {
  if (format == MeshFormat::Obj || format == MeshFormat::Off)
    throw MeshError(source + ": " + (format == MeshFormat::Obj ? "OBJ" : "OFF") +
                    " holds no tetrahedra (a tetrahedral mesh is read from .msh, .vtu or .vtk)");
}

std::vector<int> flat(const std::vector<Tet>& tets) {
  std::vector<int> f;
  f.reserve(4 * tets.size());
  for (const Tet& t : tets) f.insert(f.end(), t.begin(), t.end());
  return f;
}

}  // namespace

VolumeReadResult parse_volume_mesh(const std::string& text, MeshFormat format,
                                   const std::string& source) {
  refuse_triangle_formats(format, source);
  std::vector<std::string> warnings;
  detail::RawMesh raw = detail::read_raw(format, text, source, warnings);
  return finish(std::move(raw), std::move(warnings), source);
}

VolumeReadResult read_volume_mesh(const std::string& path) {
  const MeshFormat format = format_from_path(path);
  return parse_volume_mesh(detail::read_text(path), format, path);
}

AnyReadResult parse_any_mesh(const std::string& text, MeshFormat format,
                             const std::string& source) {
  std::vector<std::string> warnings;
  detail::RawMesh raw = detail::read_raw(format, text, source, warnings);
  if (raw.has(detail::ElementKind::Tetrahedron))
    return finish(std::move(raw), std::move(warnings), source);
  return detail::finish_triangles(std::move(raw), std::move(warnings), source);
}

AnyReadResult read_any_mesh(const std::string& path) {
  const MeshFormat format = format_from_path(path);
  return parse_any_mesh(detail::read_text(path), format, path);
}

std::string format_mesh(const TetMesh& mesh, MeshFormat format, const MeshFields& fields,
                        const MeshExtras& extras) {
  detail::check_field_sizes(fields.point_data, mesh.nodes.size(), "point", "nodes");
  detail::check_field_sizes(fields.cell_data, mesh.tets.size(), "cell", "tetrahedra");
  return detail::write_as(format, detail::output_mesh(mesh.nodes, 4, flat(mesh.tets), extras),
                          fields, extras);
}

void write_mesh(const std::string& path, const TetMesh& mesh, const MeshFields& fields,
                const MeshExtras& extras) {
  detail::write_file(path, format_mesh(mesh, format_from_path(path), fields, extras));
}

}  // namespace ralign::io
