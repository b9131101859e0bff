// Surface triangulations from files: the mesh readers' triangles (or the
// STL reader's merged facets), check_surface, orient_surface, and a
// warning for each thing done to the file's triangulation.
#include "ralign/io/surface_io.hpp"

#include <algorithm>
#include <cctype>

#include "element_split.hpp"
#include "ralign/errors.hpp"
#include "read_common.hpp"
#include "surface_topology.hpp"
#include "text_scanner.hpp"

namespace ralign::io {

namespace {

MeshFormat mesh_format(SurfaceFormat f) {
  switch (f) {
    case SurfaceFormat::Obj:
      return MeshFormat::Obj;
    case SurfaceFormat::Off:
      return MeshFormat::Off;
    case SurfaceFormat::Gmsh:
      return MeshFormat::Gmsh;
    case SurfaceFormat::Vtk:
      return MeshFormat::Vtk;
    case SurfaceFormat::Vtu:
    case SurfaceFormat::Stl:
      break;
  }
  return MeshFormat::Vtu;
}

detail::RawMesh read_raw(const std::string& bytes, SurfaceFormat format, const std::string& source,
                         std::vector<std::string>& warnings) {
  if (format == SurfaceFormat::Stl) return detail::read_stl(bytes, source);
  return detail::read_raw(mesh_format(format), bytes, source, warnings);
}

Mesh take_triangles(detail::RawMesh& raw, const std::string& source,
                    std::vector<std::string>& warnings, std::vector<int>& lines) {
  const long long tets =
      std::count(raw.kind.begin(), raw.kind.end(), detail::ElementKind::Tetrahedron);
  if (tets > 0) {
    throw MeshError(source + ": " + detail::count_of(tets, "tetrahedron", "tetrahedra") +
                    ": a volume mesh, not a surface triangulation");
  }
  detail::MeshElements e = detail::split_elements(raw, detail::ElementKind::Triangle, 3, source,
                                                  warnings, "surface", false);
  Mesh s;
  s.nodes = std::move(raw.nodes);
  s.triangles.resize(e.lines.size());
  for (std::size_t f = 0; f < s.triangles.size(); ++f)
    std::copy_n(e.nodes.begin() + 3 * f, 3, s.triangles[f].begin());
  lines = std::move(e.lines);
  return s;
}

int count_unused(const Mesh& s) {
  std::vector<char> used(s.nodes.size(), 0);
  for (const Triangle& t : s.triangles)
    for (int v : t) used[v] = 1;
  return static_cast<int>(std::count(used.begin(), used.end(), 0));
}

void count_pieces(const Mesh& s, SurfaceReadResult& r) {
  const detail::SurfaceTopology topo = detail::surface_topology(s);
  r.components = static_cast<int>(topo.closed.size());
  r.closed_components = static_cast<int>(std::count(topo.closed.begin(), topo.closed.end(), 1));
}

void say_what_was_done(const std::string& source, SurfaceReadResult& r) {
  using detail::count_of;
  if (r.merged > 0) {
    r.warnings.push_back(source + ": " + count_of(3LL * r.surface.num_triangles(), "facet corner") +
                         " merged into " + count_of(r.surface.num_nodes(), "vertex", "vertices") +
                         " (STL keeps each facet's corners apart; corners at exactly the same "
                         "coordinates are one vertex)");
  }
  if (r.unused > 0) {
    r.warnings.push_back(source + ": " + count_of(r.unused, "vertex", "vertices") +
                         " in no triangle: kept, so that vertex indices stay the file's, and "
                         "ignored");
  }
  if (r.flipped > 0) {
    r.warnings.push_back(source + ": " + count_of(r.flipped, "triangle") +
                         " reversed to orient the surface consistently (a closed piece "
                         "outward)");
  }
}

}  // namespace

SurfaceFormat surface_format_from_path(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\"), dot = path.rfind('.');
  std::string ext = dot == std::string::npos || (slash != std::string::npos && dot < slash)
                        ? ""
                        : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".obj") return SurfaceFormat::Obj;
  if (ext == ".off") return SurfaceFormat::Off;
  if (ext == ".stl") return SurfaceFormat::Stl;
  if (ext == ".msh") return SurfaceFormat::Gmsh;
  if (ext == ".vtk") return SurfaceFormat::Vtk;
  if (ext == ".vtu") return SurfaceFormat::Vtu;
  throw InputError(path + ": unknown surface format '" + ext +
                   "' (expected .obj, .off, .stl, .msh, .vtk or .vtu)");
}

SurfaceReadResult parse_surface(const std::string& bytes, SurfaceFormat format,
                                const std::string& source) {
  SurfaceReadResult r;
  std::vector<std::string> warnings;
  detail::RawMesh raw = read_raw(bytes, format, source, warnings);
  std::vector<int> lines;
  r.surface = take_triangles(raw, source, warnings, lines);
  if (format == SurfaceFormat::Stl)
    r.merged = 3 * r.surface.num_triangles() - r.surface.num_nodes();
  const std::vector<MeshIssue> issues = check_surface(r.surface, 1);
  if (!issues.empty()) throw MeshError(detail::issue_message(source, issues.front(), lines));
  r.unused = count_unused(r.surface);
  count_pieces(r.surface, r);
  r.flipped = orient_surface(r.surface);
  r.warnings = std::move(warnings);
  say_what_was_done(source, r);
  return r;
}

SurfaceReadResult read_surface(const std::string& path) {
  const SurfaceFormat format = surface_format_from_path(path);
  return parse_surface(detail::read_text(path), format, path);
}

}  // namespace ralign::io
