#include "fuzz_bodies.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "mesh/topology.hpp"
#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/errors.hpp"
#include "ralign/io/curve_json.hpp"
#include "ralign/io/surface_io.hpp"
#include "ralign/io/surface_json.hpp"
#include "ralign/io/volume_mesh_io.hpp"
#include "step/aligner_impl.hpp"

namespace ralign::fuzz {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw PropertyFailure(what);
}

// Fuzz inputs are small; these keep one input's work to milliseconds.
constexpr int kMaxIterations = 8;
constexpr std::size_t kMaxFrames = 6;

AlignOptions fuzz_options() {
  AlignOptions o;
  o.max_iterations = kMaxIterations;
  return o;
}

// What every result must satisfy, whatever the input: one finite position a
// node; nodes in no triangle stay where they are; an aligned plane mesh is
// not tangled.
void check_result(const Aligner& aligner, const Alignment& a) {
  const Mesh& ref = aligner.reference();
  if (a.report.status == AlignStatus::Rejected) return;
  const auto& p = a.state.positions;
  require(p.size() == ref.nodes.size(), "a position a node");
  const Topology& topo = aligner.impl().ref.topo;
  for (int v = 0; v < ref.num_nodes(); ++v) {
    require(p[v].allFinite(), "finite positions");
    if (topo.triangles_begin(v) == topo.triangles_end(v))
      require(p[v] == ref.nodes[v], "a node in no triangle stays where it is");
  }
  if (a.report.status == AlignStatus::Aligned && is_planar(ref)) {
    Mesh moved = ref;
    moved.nodes = p;
    require(count_inverted(moved) == 0, "an aligned plane mesh has no inverted triangle");
  }
}

Box2 xy_box(const std::vector<Vec3>& nodes) {
  Box2 b;
  for (const Vec3& p : nodes) b.extend(p.head<2>());
  return b;
}

// A closed curve of 12 points around the middle of the mesh's xy box.
std::vector<CurveSpec> circle_inside(const Mesh& mesh) {
  const Box2 b = xy_box(mesh.nodes);
  const Vec2 c = 0.5 * (b.lo + b.hi);
  const double r = 0.2 * (b.hi - b.lo).minCoeff();
  CurveSpec s;
  s.id = "fuzz";
  s.closed = true;
  for (int k = 0; k < 12; ++k) {
    const double t = 2 * M_PI * k / 12;
    s.points.emplace_back(c.x() + r * std::cos(t), c.y() + r * std::sin(t));
  }
  return {s};
}

void align_check(const Mesh& mesh, const std::vector<CurveSpec>& curves) {
  Aligner aligner(mesh, fuzz_options());  // the mesh passed check_mesh
  try {
    check_result(aligner, aligner.solve(curves, Start::Cold));
  } catch (const InputError&) {
    // a curve that leaves the mesh, or a bad document: refused, as it must be
  }
}

// An n x n grid square over the box of the points, 20% wider; empty when
// the points leave no finite, non-degenerate square.
Mesh grid_around(const std::vector<CurveSpec>& curves, int n = 10) {
  Box2 b;
  for (const CurveSpec& c : curves)
    for (const Vec2& p : c.points) b.extend(p);
  const double side = 1.4 * (b.hi - b.lo).maxCoeff();
  const Vec2 lo = 0.5 * (b.lo + b.hi) - Vec2::Constant(0.5 * side);
  if (b.empty() || !(side > 0) || !std::isfinite(side) || !lo.allFinite()) return {};
  return triangulated_grid(n, n, lo.x(), lo.x() + side, lo.y(), lo.y() + side);
}

bool same_document(const CurveDocument& a, const CurveDocument& b) {
  if (a.step != b.step || !(a.time == b.time) || a.curves.size() != b.curves.size()) return false;
  for (std::size_t c = 0; c < a.curves.size(); ++c) {
    const CurveSpec &x = a.curves[c], &y = b.curves[c];
    if (x.id != y.id || x.points != y.points || x.closed != y.closed || x.corners != y.corners ||
        x.prescribed != y.prescribed || !(x.plane == y.plane))
      return false;
  }
  return true;
}

void check_round_trip(const CurveDocument& doc) {
  const CurveDocument again = io::parse_curve_document(io::to_json(doc), "fuzz (written back)");
  require(same_document(doc, again), "a curve document reads back equal from to_json");
}

// A grid the document's curves fit in, or none when they leave no usable one.
bool aligner_for(const std::vector<CurveDocument>& docs, std::optional<Aligner>& out) {
  std::vector<CurveSpec> all;
  for (const CurveDocument& d : docs) all.insert(all.end(), d.curves.begin(), d.curves.end());
  Mesh grid = grid_around(all);
  if (grid.triangles.empty()) return false;
  try {
    out.emplace(std::move(grid), fuzz_options());
  } catch (const MeshError&) {
    return false;  // a box so far out or so thin that its grid is degenerate
  }
  return true;
}

// The file's extras as a reader found them: what a written file must give again.
bool same_extras(const io::MeshExtras& a, const io::MeshExtras& b) {
  if (a.reoriented.size() != b.reoriented.size() ||
      a.other_elements.size() != b.other_elements.size())
    return false;
  for (std::size_t k = 0; k < a.reoriented.size(); ++k)
    if (a.reoriented[k].element != b.reoriented[k].element ||
        a.reoriented[k].nodes != b.reoriented[k].nodes)
      return false;
  for (std::size_t k = 0; k < a.other_elements.size(); ++k) {
    const io::FileElement &x = a.other_elements[k], &y = b.other_elements[k];
    if (x.type != y.type || x.nodes != y.nodes || x.position != y.position || x.tag != y.tag)
      return false;
  }
  return a.gmsh.node_tags == b.gmsh.node_tags && a.gmsh.element_tags == b.gmsh.element_tags &&
         a.point_data.size() == b.point_data.size() && a.cell_data.size() == b.cell_data.size();
}

// Surfaces as documents compare by every field.
bool same_surfaces(const SurfaceDocument& a, const SurfaceDocument& b) {
  if (a.step != b.step || !(a.time == b.time) || a.surfaces.size() != b.surfaces.size())
    return false;
  for (std::size_t s = 0; s < a.surfaces.size(); ++s) {
    const SurfaceSpec &x = a.surfaces[s], &y = b.surfaces[s];
    if (x.id != y.id || !(x.feature_angle == y.feature_angle) ||
        x.feature_edges != y.feature_edges || x.prescribed != y.prescribed ||
        x.triangulation.nodes != y.triangulation.nodes ||
        x.triangulation.triangles != y.triangulation.triangles)
      return false;
  }
  return true;
}

// A document or frame that names a surface file: not followed by the fuzzer.
bool names_a_file(std::string_view bytes) {
  return bytes.find("\"file\"") != std::string_view::npos;
}

}  // namespace

void mesh_input(io::MeshFormat format, std::string_view bytes) {
  io::ReadResult read;
  try {
    read = io::parse_mesh(std::string(bytes), format, "fuzz");
  } catch (const InputError&) {
    return;  // refused with a message: what bad input gets
  }
  const io::ReadResult again = io::parse_mesh(io::format_mesh(read.mesh, format), format, "again");
  require(again.mesh.nodes == read.mesh.nodes, "written nodes read back bit-identical");
  require(again.mesh.triangles == read.mesh.triangles, "written triangles read back the same");
  const io::ReadResult whole =
      io::parse_mesh(io::format_mesh(read.mesh, format, {}, read.extras), format, "whole");
  require(whole.mesh.nodes == read.mesh.nodes && whole.mesh.triangles == read.mesh.triangles,
          "written with its extras, the mesh reads back the same");
  require(same_extras(whole.extras, read.extras), "written with its extras, they read back");
  align_check(read.mesh, circle_inside(read.mesh));
}

void volume_msh_input(std::string_view bytes) {
  io::VolumeReadResult read;
  try {
    read = io::parse_volume_mesh(std::string(bytes), io::MeshFormat::Gmsh, "fuzz");
  } catch (const InputError&) {
    return;
  }
  require(check_tet_mesh(read.mesh, 1).empty() && count_inverted(read.mesh) == read.inverted,
          "an accepted tetrahedral mesh is valid and its inverted count right");
  const io::VolumeReadResult bare = io::parse_volume_mesh(
      io::format_mesh(read.mesh, io::MeshFormat::Gmsh), io::MeshFormat::Gmsh, "bare");
  require(
      bare.mesh.nodes == read.mesh.nodes && bare.mesh.tets == read.mesh.tets && bare.flipped == 0,
      "written tetrahedra read back bit-identical and oriented");
  const io::VolumeReadResult whole =
      io::parse_volume_mesh(io::format_mesh(read.mesh, io::MeshFormat::Gmsh, {}, read.extras),
                            io::MeshFormat::Gmsh, "whole");
  require(whole.mesh.nodes == read.mesh.nodes && whole.mesh.tets == read.mesh.tets,
          "written with its extras, the tetrahedral mesh reads back the same");
  require(same_extras(whole.extras, read.extras), "written with its extras, they read back");
}

void stl_input(std::string_view bytes) {
  io::SurfaceReadResult read;
  try {
    read = io::parse_surface(std::string(bytes), io::SurfaceFormat::Stl, "fuzz");
  } catch (const InputError&) {
    return;
  }
  require(io::check_surface(read.surface, 1).empty(), "an accepted surface passes check_surface");
  Mesh oriented = read.surface;
  require(io::orient_surface(oriented) == 0, "an accepted surface is oriented already");
  const io::SurfaceReadResult obj = io::parse_surface(
      io::format_mesh(read.surface, io::MeshFormat::Obj), io::SurfaceFormat::Obj, "obj");
  require(obj.surface.nodes == read.surface.nodes &&
              obj.surface.triangles == read.surface.triangles && obj.flipped == 0,
          "a surface written as OBJ reads back bit-identical");
}

void surface_document_input(std::string_view bytes) {
  if (names_a_file(bytes)) return;
  SurfaceDocument doc;
  try {
    doc = io::parse_surface_document(std::string(bytes), "fuzz");
  } catch (const InputError&) {
    return;
  }
  require(same_surfaces(doc, io::parse_surface_document(io::to_json(doc), "again")),
          "a surface document reads back equal from to_json");
  const std::vector<SurfaceDocument> frame =
      io::parse_surface_stream(io::to_json_frame(doc) + "\n", "frame", &doc);
  require(frame.size() == 1 && same_surfaces(frame[0], doc),
          "a document's own vertices read back as a frame of it");
}

void surface_stream_input(std::string_view bytes) {
  if (names_a_file(bytes)) return;
  std::vector<SurfaceDocument> frames;
  try {
    frames = io::parse_surface_stream(std::string(bytes), "fuzz");
  } catch (const InputError&) {
    return;
  }
  if (frames.empty()) return;
  std::string text = io::to_json(frames.front()) + "\n";
  for (std::size_t k = 1; k < frames.size(); ++k) text += io::to_json_frame(frames[k]) + "\n";
  const std::vector<SurfaceDocument> again = io::parse_surface_stream(text, "again");
  require(again.size() == frames.size(), "a stream written back has its frames");
  for (std::size_t k = 0; k < frames.size(); ++k)
    require(same_surfaces(frames[k], again[k]), "each frame of a stream reads back equal");
}

void curve_document_input(std::string_view bytes) {
  CurveDocument doc;
  try {
    doc = io::parse_curve_document(std::string(bytes), "fuzz");
  } catch (const InputError&) {
    return;
  }
  check_round_trip(doc);
  std::optional<Aligner> aligner;
  if (!aligner_for({doc}, aligner)) return;
  try {
    check_result(*aligner, aligner->solve(doc.curves, Start::Cold));
  } catch (const InputError&) {
  }
}

void curve_stream_input(std::string_view bytes) {
  std::vector<CurveDocument> frames;
  try {
    frames = io::parse_curve_stream(std::string(bytes), "fuzz");
  } catch (const InputError&) {
    return;
  }
  for (const CurveDocument& d : frames) check_round_trip(d);
  if (frames.size() > kMaxFrames) frames.resize(kMaxFrames);
  std::optional<Aligner> aligner;
  if (!aligner_for(frames, aligner)) return;
  for (const CurveDocument& frame : frames) {  // as ralign track steps
    try {
      const Alignment a = aligner->solve(frame.curves, Start::Warm);
      check_result(*aligner, a);
      if (a.report.status == AlignStatus::Aligned) aligner->commit(a.state);
    } catch (const InputError&) {
    }
  }
}

void run_body(const std::string& name, std::string_view bytes) {
  if (name == "msh41" || name == "msh22") return mesh_input(io::MeshFormat::Gmsh, bytes);
  if (name == "vtk") return mesh_input(io::MeshFormat::Vtk, bytes);
  if (name == "vtu") return mesh_input(io::MeshFormat::Vtu, bytes);
  if (name == "obj") return mesh_input(io::MeshFormat::Obj, bytes);
  if (name == "off") return mesh_input(io::MeshFormat::Off, bytes);
  if (name == "curve_json") return curve_document_input(bytes);
  if (name == "curve_stream") return curve_stream_input(bytes);
  if (name == "volume_msh") return volume_msh_input(bytes);
  if (name == "stl") return stl_input(bytes);
  if (name == "surface_json") return surface_document_input(bytes);
  if (name == "surface_stream") return surface_stream_input(bytes);
#if RALIGN_FUZZ_SERVER  // built with the service
  if (name == "server_request") return server_request_input(bytes);
#endif
  throw std::invalid_argument("no fuzz body named '" + name + "'");
}

}  // namespace ralign::fuzz
