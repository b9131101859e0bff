// Dispatch by format, and what every reader's mesh goes through before use:
// check_mesh, consistent orientation, the count of inverted triangles.
#include "ralign/io/mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "formats.hpp"
#include "ralign/errors.hpp"
#include "text_scanner.hpp"

namespace ralign::io {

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

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeshError("cannot open " + path + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

ReadResult finish(Mesh mesh, std::vector<std::string> warnings, const std::string& source) {
  std::vector<MeshIssue> issues = check_mesh(mesh, 1);
  if (!issues.empty()) throw MeshError(source + ": " + issues.front().message);
  ReadResult r;
  r.flipped = orient_consistently(mesh);
  r.inverted = count_inverted(mesh);
  if (r.inverted > 0) {
    warnings.push_back(source + ": " + detail::count_of(r.inverted, "inverted triangle") +
                       " in the starting mesh; the untangler will repair them");
  }
  r.mesh = std::move(mesh);
  r.warnings = std::move(warnings);
  return r;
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

Mesh read_as(MeshFormat format, std::string_view text, const std::string& source,
             std::vector<std::string>& warnings) {
  switch (format) {
    case MeshFormat::Gmsh:
      return detail::read_gmsh(text, source, warnings);
    case MeshFormat::Vtk:
      return detail::read_vtk(text, source, warnings);
    case MeshFormat::Vtu:
      return detail::read_vtu(text, source, warnings);
    case MeshFormat::Obj:
      return detail::read_obj(text, source, warnings);
    case MeshFormat::Off:
      return detail::read_off(text, source, warnings);
  }
  throw std::invalid_argument("unknown MeshFormat value");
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
  Mesh mesh = read_as(format, text, source, warnings);
  return finish(std::move(mesh), std::move(warnings), source);
}

ReadResult read_mesh(const std::string& path) {
  const MeshFormat format = format_from_path(path);
  return parse_mesh(read_text(path), format, path);
}

std::string format_mesh(const Mesh& mesh, MeshFormat format, const MeshFields& fields) {
  check_field_sizes(fields.point_data, mesh.nodes.size(), "point", "nodes");
  check_field_sizes(fields.cell_data, mesh.triangles.size(), "cell", "triangles");
  switch (format) {
    case MeshFormat::Gmsh:
      return detail::write_msh(mesh);
    case MeshFormat::Vtk:
      return detail::write_vtk(mesh, fields);
    case MeshFormat::Vtu:
      return detail::write_vtu(mesh, fields);
    case MeshFormat::Obj:
      return detail::write_obj(mesh);
    case MeshFormat::Off:
      return detail::write_off(mesh);
  }
  throw std::invalid_argument("unknown MeshFormat value");
}

void write_mesh(const std::string& path, const Mesh& mesh, const MeshFields& fields) {
  const std::string text = format_mesh(mesh, format_from_path(path), fields);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
    throw std::runtime_error("cannot open " + path + " for writing: " + std::strerror(errno));
  out << text;
  out.close();
  if (!out) throw std::runtime_error("error writing " + path);
}

}  // namespace ralign::io
