// Dispatch by format, and what every reader's triangle mesh goes through
// before use: the triangles taken out of the file's elements, check_mesh,
// consistent orientation (recorded, so that writers give the file's order
// back), the count of inverted triangles.
#include "ralign/io/mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "element_split.hpp"
#include "formats.hpp"
#include "ralign/errors.hpp"
#include "ralign/quality.hpp"
#include "read_common.hpp"
#include "text_scanner.hpp"
#include "write_common.hpp"

namespace ralign::io {

namespace detail {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeshError("cannot open " + path + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

RawMesh read_raw(MeshFormat format, std::string_view text, const std::string& source,
                 Warnings& warnings) {
  switch (format) {
    case MeshFormat::Gmsh:
      return read_gmsh(text, source, warnings);
    case MeshFormat::Vtk:
      return read_vtk(text, source, warnings);
    case MeshFormat::Vtu:
      return read_vtu(text, source, warnings);
    case MeshFormat::Obj:
      return read_obj(text, source, warnings);
    case MeshFormat::Off:
      return read_off(text, source, warnings);
  }
  throw std::invalid_argument("unknown MeshFormat value");
}

std::string issue_message(const std::string& source, const MeshIssue& issue,
                          const std::vector<int>& lines) {
  const bool of_element = issue.kind != MeshIssue::Kind::NoTriangles &&
                          issue.kind != MeshIssue::Kind::NonFinite &&
                          issue.kind != MeshIssue::Kind::TooLarge;
  if (of_element && issue.index >= 0 && static_cast<std::size_t>(issue.index) < lines.size() &&
      lines[issue.index] > 0) {
    return source + ":" + std::to_string(lines[issue.index]) + ": " + issue.message;
  }
  return source + ": " + issue.message;
}

void check_field_sizes(const std::vector<std::pair<std::string, std::vector<double>>>& fields,
                       std::size_t expected, const char* kind, const char* of) {
  for (const auto& [name, values] : fields) {
    if (name.empty()) throw std::invalid_argument(std::string(kind) + " field without a name");
    if (values.size() != expected) {
      throw std::invalid_argument(std::string(kind) + " field '" + name + "' has " +
                                  std::to_string(values.size()) + " values, the mesh has " +
                                  std::to_string(expected) + " " + of);
    }
  }
}

namespace {

Mesh take_triangles(RawMesh& raw, const std::string& source, std::vector<std::string>& warnings,
                    std::vector<int>& lines) {
  const long long tets = std::count(raw.kind.begin(), raw.kind.end(), ElementKind::Tetrahedron);
  if (tets > 0) {
    throw MeshError(source + ": " + count_of(tets, "tetrahedron", "tetrahedra") +
                    ": a volume mesh, not a triangle mesh (read it with read_volume_mesh)");
  }
  MeshElements e = split_elements(raw, ElementKind::Triangle, 3, source, warnings, "triangle mesh");
  Mesh mesh;
  mesh.nodes = std::move(raw.nodes);
  mesh.triangles.resize(e.lines.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    std::copy_n(e.nodes.begin() + 3 * f, 3, mesh.triangles[f].begin());
  lines = std::move(e.lines);
  return mesh;
}

}  // namespace

ReadResult finish_triangles(RawMesh raw, std::vector<std::string> warnings,
                            const std::string& source) {
  std::vector<int> lines;
  Mesh mesh = take_triangles(raw, source, warnings, lines);
  std::vector<MeshIssue> issues = check_mesh(mesh, 1);
  if (!issues.empty()) throw MeshError(issue_message(source, issues.front(), lines));
  ReadResult r;
  r.extras = std::move(raw.extras);
  r.extras.source = source;
  const std::vector<Triangle> given = mesh.triangles;
  r.flipped = orient_consistently(mesh);
  if (r.flipped > 0) record_reoriented(given, mesh.triangles, r.extras);
  // Measured on the mesh itself: in its plane, or on the surface (a closed
  // surface has no inverted triangle for facing away from z).
  r.inverted = summarize_quality(mesh).inverted;
  if (r.inverted > 0) {
    warnings.push_back(source + ": " + count_of(r.inverted, "inverted triangle") +
                       " in the starting mesh; the untangler will repair them");
  }
  r.mesh = std::move(mesh);
  r.warnings = std::move(warnings);
  return r;
}

}  // namespace detail

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// ".msh" for "dir.v2/grid.MSH"; "" when the file name has no dot.
std::string extension_of(const std::string& path) {
  std::size_t slash = path.find_last_of("/\\");
  std::size_t dot = path.rfind('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return lower(path.substr(dot));
}

std::vector<int> flat(const std::vector<Triangle>& triangles) {
  std::vector<int> f;
  f.reserve(3 * triangles.size());
  for (const Triangle& t : triangles) f.insert(f.end(), t.begin(), t.end());
  return f;
}

}  // namespace

MeshFormat format_from_path(const std::string& path) {
  const std::string ext = extension_of(path);
  if (ext.empty()) {
    throw InputError(path +
                     ": no file extension to tell the mesh format (.msh, .vtk, .vtu, .obj, .off)");
  }
  try {
    return format_from_name(ext.substr(1));
  } catch (const InputError&) {
    throw InputError(path + ": unknown mesh format '" + ext +
                     "' (expected .msh, .vtk, .vtu, .obj or .off)");
  }
}

MeshFormat format_from_name(const std::string& name) {
  const std::string n = lower(name);
  if (n == "msh" || n == "gmsh") return MeshFormat::Gmsh;
  if (n == "vtk") return MeshFormat::Vtk;
  if (n == "vtu") return MeshFormat::Vtu;
  if (n == "obj") return MeshFormat::Obj;
  if (n == "off") return MeshFormat::Off;
  throw InputError("unknown mesh format '" + name + "' (expected msh, gmsh, vtk, vtu, obj or off)");
}

ReadResult parse_mesh(const std::string& text, MeshFormat format, const std::string& source) {
  std::vector<std::string> warnings;
  detail::RawMesh raw = detail::read_raw(format, text, source, warnings);
  return detail::finish_triangles(std::move(raw), std::move(warnings), source);
}

ReadResult read_mesh(const std::string& path) {
  const MeshFormat format = format_from_path(path);
  return parse_mesh(detail::read_text(path), format, path);
}

std::string format_mesh(const Mesh& mesh, MeshFormat format, const MeshFields& fields,
                        const MeshExtras& extras) {
  detail::check_field_sizes(fields.point_data, mesh.nodes.size(), "point", "nodes");
  detail::check_field_sizes(fields.cell_data, mesh.triangles.size(), "cell", "triangles");
  return detail::write_as(format, detail::output_mesh(mesh.nodes, 3, flat(mesh.triangles), extras),
                          fields, extras);
}

void write_mesh(const std::string& path, const Mesh& mesh, const MeshFields& fields,
                const MeshExtras& extras) {
  detail::write_file(path, format_mesh(mesh, format_from_path(path), fields, extras));
}

}  // namespace ralign::io
