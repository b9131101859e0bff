// The surface document in JSON: types checked field by field here, so that
// a message names the surface and the field; the triangulation by
// check_surface; the options (feature edges, prescribed vertices) against
// the triangulation.
#include "ralign/io/surface_json.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <filesystem>
#include <set>
#include <sstream>
#include <unordered_map>

#include "json_support.hpp"
#include "ralign/errors.hpp"
#include "ralign/io/surface_io.hpp"
#include "read_common.hpp"
#include "surface_topology.hpp"

namespace ralign::io {

namespace {

using detail::fits;
using nlohmann::json;
namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw InputError(where + ": " + what);
}

// "surface 'body'" when the surface has a usable id, else "surface 3".
std::string surface_name(const json& s, std::size_t index) {
  auto id = s.find("id");
  if (id != s.end() && id->is_string() && !id->get_ref<const std::string&>().empty())
    return "surface '" + id->get<std::string>() + "'";
  return "surface " + std::to_string(index);
}

const json* array_field(const json& s, const char* key, const std::string& where) {
  auto it = s.find(key);
  if (it == s.end()) return nullptr;
  if (!it->is_array()) fail(where, std::string(key) + " is not an array");
  return &*it;
}

// --- fields ---

Vec3 parse_vertex(const json& p, const std::string& where) {
  if (!p.is_array() || p.size() != 3)
    fail(where,
         "is not [x, y, z]" +
             (p.is_array() ? " (" + std::to_string(p.size()) + " coordinates)" : std::string()));
  static const char* const kNames[] = {"x", "y", "z"};
  for (std::size_t k = 0; k < 3; ++k)
    if (!p[k].is_number()) fail(where, std::string(kNames[k]) + " is not a number");
  return {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
}

std::vector<Vec3> parse_vertices(const json& list, const std::string& where) {
  std::vector<Vec3> v;
  v.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i)
    v.push_back(parse_vertex(list[i], where + " vertices[" + std::to_string(i) + "]"));
  return v;
}

int parse_index(const json& v, const std::string& where, const std::string& field) {
  if (!v.is_number_integer()) fail(where, field + " is not an integer");
  if (!fits(v, INT_MIN, INT_MAX)) fail(where, field + " = " + v.dump() + " is out of range");
  return v.get<int>();
}

template <std::size_t N>
std::vector<std::array<int, N>> parse_tuples(const json& list, const char* key,
                                             const std::string& where) {
  std::vector<std::array<int, N>> out;
  out.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string field = std::string(key) + "[" + std::to_string(i) + "]";
    const json& t = list[i];
    if (!t.is_array() || t.size() != N)
      fail(where, field + " is not " + std::to_string(N) + " vertex indices");
    std::array<int, N> a;
    for (std::size_t k = 0; k < N; ++k)
      a[k] = parse_index(t[k], where, field + "[" + std::to_string(k) + "]");
    out.push_back(a);
  }
  return out;
}

std::vector<int> parse_indices(const json& s, const char* key, const std::string& where) {
  std::vector<int> out;
  if (const json* list = array_field(s, key, where)) {
    for (std::size_t i = 0; i < list->size(); ++i)
      out.push_back(
          parse_index((*list)[i], where, std::string(key) + "[" + std::to_string(i) + "]"));
  }
  return out;
}

double parse_feature_angle(const json& s, const std::string& where) {
  auto a = s.find("feature_angle");
  if (a == s.end()) return SurfaceSpec().feature_angle;
  if (!a->is_number()) fail(where, "feature_angle is not a number");
  const double deg = a->get<double>();
  if (!(deg >= 0 && deg <= 180))
    fail(where, "feature_angle " + a->dump() + " is not between 0 and 180 degrees");
  return deg;
}

// --- the triangulation ---

// check_surface's first issue, named after the surface.
void check_triangulation(const Mesh& t, const std::string& where) {
  const std::vector<MeshIssue> issues = check_surface(t, 1);
  if (!issues.empty()) fail(where, issues.front().message);
}

Mesh inline_triangulation(const json& s, const std::string& where) {
  const json* vertices = array_field(s, "vertices", where);
  const json* triangles = array_field(s, "triangles", where);
  if (!vertices || !triangles) fail(where, "needs \"file\", or \"vertices\" and \"triangles\"");
  Mesh t;
  t.nodes = parse_vertices(*vertices, where);
  t.triangles = parse_tuples<3>(*triangles, "triangles", where);
  check_triangulation(t, where);
  orient_surface(t);
  return t;
}

std::string resolve(const std::string& file, const std::string& base_dir) {
  const fs::path p(file);
  return p.is_absolute() || base_dir.empty() ? file : (fs::path(base_dir) / p).string();
}

Mesh file_triangulation(const std::string& path, const std::string& where,
                        std::vector<std::string>* warnings) {
  try {
    SurfaceReadResult r = read_surface(path);
    if (warnings) warnings->insert(warnings->end(), r.warnings.begin(), r.warnings.end());
    return std::move(r.surface);
  } catch (const InputError& e) {
    fail(where, e.what());
  }
}

// --- options against the triangulation ---

void check_feature_edges(const SurfaceSpec& spec, const std::string& where) {
  std::set<std::uint64_t> edges, seen;
  for (const Triangle& t : spec.triangulation.triangles)
    for (int j = 0; j < 3; ++j) edges.insert(detail::edge_key(t[j], t[(j + 1) % 3]));
  for (std::size_t i = 0; i < spec.feature_edges.size(); ++i) {
    const auto& [a, b] = spec.feature_edges[i];
    const std::string field = "feature_edges[" + std::to_string(i) + "] = [" + std::to_string(a) +
                              ", " + std::to_string(b) + "]";
    if (!edges.count(detail::edge_key(a, b)))
      fail(where, field + " is not an edge of the triangulation");
    if (!seen.insert(detail::edge_key(a, b)).second) fail(where, field + " is given twice");
  }
}

void check_prescribed(const SurfaceSpec& spec, const std::string& where) {
  std::vector<char> used(spec.triangulation.nodes.size(), 0);
  for (const Triangle& t : spec.triangulation.triangles)
    for (int v : t) used[v] = 1;
  std::set<int> seen;
  for (std::size_t i = 0; i < spec.prescribed.size(); ++i) {
    const int v = spec.prescribed[i];
    const std::string field = "prescribed[" + std::to_string(i) + "] = " + std::to_string(v);
    if (v < 0 || v >= static_cast<int>(used.size()))
      fail(where, field + " is not a vertex (the surface has " + std::to_string(used.size()) +
                      " vertices)");
    if (!used[v]) fail(where, field + " is a vertex in no triangle");
    if (!seen.insert(v).second) fail(where, field + " is given twice");
  }
}

SurfaceSpec parse_surface(const json& s, std::size_t index, const std::string& source,
                          const std::string& base_dir, std::vector<std::string>* warnings) {
  if (!s.is_object()) fail(source, "surface " + std::to_string(index) + " is not an object");
  std::string where = source + ": " + surface_name(s, index);
  SurfaceSpec spec;
  if (auto id = s.find("id"); id != s.end()) {
    if (!id->is_string()) fail(where, "id is not a string");
    spec.id = id->get<std::string>();
  }
  if (auto file = s.find("file"); file != s.end()) {
    if (!file->is_string() || file->get_ref<const std::string&>().empty())
      fail(where, "file is not a file name");
    if (s.contains("vertices") || s.contains("triangles"))
      fail(where, "has both \"file\" and \"vertices\"/\"triangles\"; give one");
    const std::string path = resolve(file->get<std::string>(), base_dir);
    if (spec.id.empty()) spec.id = fs::path(path).stem().string();
    spec.triangulation = file_triangulation(path, where, warnings);
  } else {
    if (spec.id.empty()) fail(where, "a surface given inline needs an \"id\"");
    spec.triangulation = inline_triangulation(s, where);
  }
  where = source + ": surface '" + spec.id + "'";
  spec.feature_angle = parse_feature_angle(s, where);
  if (const json* edges = array_field(s, "feature_edges", where))
    spec.feature_edges = parse_tuples<2>(*edges, "feature_edges", where);
  spec.prescribed = parse_indices(s, "prescribed", where);
  check_feature_edges(spec, where);
  check_prescribed(spec, where);
  return spec;
}

const json& surfaces_of(const json& j, const std::string& source) {
  if (!j.is_object()) fail(source, "a surface document is a JSON object with \"surfaces\"");
  auto surfaces = j.find("surfaces");
  if (surfaces == j.end()) fail(source, "missing \"surfaces\"");
  if (!surfaces->is_array()) fail(source, "\"surfaces\" is not an array");
  return *surfaces;
}

SurfaceDocument parse_document(const json& j, const std::string& source,
                               const std::string& base_dir, std::vector<std::string>* warnings) {
  const json& surfaces = surfaces_of(j, source);
  SurfaceDocument doc;
  std::unordered_map<std::string, std::size_t> index_of;
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    doc.surfaces.push_back(parse_surface(surfaces[i], i, source, base_dir, warnings));
    auto [it, fresh] = index_of.emplace(doc.surfaces.back().id, i);
    if (!fresh)
      fail(source, "surface " + std::to_string(i) + ": id '" + it->first + "' is surface " +
                       std::to_string(it->second) + "'s too");
  }
  detail::parse_step_and_time<InputError>(j, source, doc);
  return doc;
}

// --- stream frames after the declaration ---

// Two triangle lists alike but for orientation (a frame may repeat the
// triangles as the user gave them; the declaration holds them oriented).
bool same_triangles(const std::vector<Triangle>& a, const std::vector<Triangle>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t f = 0; f < a.size(); ++f) {
    Triangle x = a[f], y = b[f];
    std::sort(x.begin(), x.end());
    std::sort(y.begin(), y.end());
    if (x != y) return false;
  }
  return true;
}

// A frame's surface: the declared one with the frame's vertices.
SurfaceSpec frame_surface(const json& s, const SurfaceSpec& declared, const std::string& where) {
  if (s.contains("file")) fail(where, "a frame after the declaration gives vertices, not a file");
  const json* vertices = array_field(s, "vertices", where);
  if (!vertices) fail(where, "missing \"vertices\"");
  SurfaceSpec spec = declared;
  spec.triangulation.nodes = parse_vertices(*vertices, where);
  if (spec.triangulation.nodes.size() != declared.triangulation.nodes.size())
    fail(where, std::to_string(spec.triangulation.nodes.size()) +
                    " vertices, the declaration has " +
                    std::to_string(declared.triangulation.nodes.size()));
  if (const json* triangles = array_field(s, "triangles", where)) {
    if (!same_triangles(parse_tuples<3>(*triangles, "triangles", where),
                        declared.triangulation.triangles))
      fail(where, "triangles differ from the declaration's (a stream keeps its connectivity)");
  }
  if (s.contains("feature_angle") && parse_feature_angle(s, where) != declared.feature_angle)
    fail(where, "feature_angle differs from the declaration's");
  if (const json* edges = array_field(s, "feature_edges", where)) {
    if (parse_tuples<2>(*edges, "feature_edges", where) != declared.feature_edges)
      fail(where, "feature_edges differ from the declaration's");
  }
  if (s.contains("prescribed") && parse_indices(s, "prescribed", where) != declared.prescribed)
    fail(where, "prescribed differs from the declaration's");
  // The connectivity passed when declared; a moved surface can still
  // degenerate or leave the coordinate range.
  check_triangulation(spec.triangulation, where);
  return spec;
}

SurfaceDocument parse_frame(const json& j, const std::string& source,
                            const SurfaceDocument& declared) {
  const json& surfaces = surfaces_of(j, source);
  std::unordered_map<std::string, std::size_t> declared_index;
  for (std::size_t i = 0; i < declared.surfaces.size(); ++i)
    declared_index.emplace(declared.surfaces[i].id, i);
  std::vector<const json*> given(declared.surfaces.size(), nullptr);
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const json& s = surfaces[i];
    const std::string name = s.is_object() ? surface_name(s, i) : "surface " + std::to_string(i);
    auto id = s.is_object() ? s.find("id") : s.end();
    if (!s.is_object() || id == s.end() || !id->is_string())
      fail(source, name + ": a frame names each surface by its \"id\"");
    auto it = declared_index.find(id->get<std::string>());
    if (it == declared_index.end()) fail(source, name + " is not declared");
    if (given[it->second]) fail(source, name + " is given twice");
    given[it->second] = &s;
  }
  SurfaceDocument doc;
  for (std::size_t i = 0; i < given.size(); ++i) {
    const std::string where = source + ": surface '" + declared.surfaces[i].id + "'";
    if (!given[i]) fail(where, "is missing (every frame gives each declared surface's vertices)");
    doc.surfaces.push_back(frame_surface(*given[i], declared.surfaces[i], where));
  }
  detail::parse_step_and_time<InputError>(j, source, doc);
  return doc;
}

std::string folder_of(const std::string& path) { return fs::path(path).parent_path().string(); }

nlohmann::ordered_json vertices_json(const Mesh& t) {
  nlohmann::ordered_json v = nlohmann::ordered_json::array();
  for (const Vec3& p : t.nodes) v.push_back({p.x(), p.y(), p.z()});
  return v;
}

}  // namespace

SurfaceDocument parse_surface_document(const std::string& json_text, const std::string& source,
                                       const std::string& base_dir,
                                       std::vector<std::string>* warnings) {
  return parse_document(detail::parse_json<InputError>(json_text, source), source, base_dir,
                        warnings);
}

SurfaceDocument read_surface_document(const std::string& path, std::vector<std::string>* warnings) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".json") {
    return parse_surface_document(detail::read_text(path), path, folder_of(path), warnings);
  }
  if (ext == ".jsonl") throw InputError(path + ": a stream of surface frames, not a document");
  SurfaceReadResult r = read_surface(path);  // InputError for an unknown extension
  if (warnings) warnings->insert(warnings->end(), r.warnings.begin(), r.warnings.end());
  SurfaceDocument doc;
  SurfaceSpec spec;
  spec.id = fs::path(path).stem().string();
  spec.triangulation = std::move(r.surface);
  doc.surfaces.push_back(std::move(spec));
  return doc;
}

std::vector<SurfaceDocument> parse_surface_stream(const std::string& text,
                                                  const std::string& source,
                                                  const SurfaceDocument* declared,
                                                  const std::string& base_dir,
                                                  std::vector<std::string>* warnings) {
  std::vector<SurfaceDocument> frames;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = source + ":" + std::to_string(number);
    const json j = detail::parse_json<InputError>(line, where);
    if (!declared && frames.empty()) {
      frames.push_back(parse_document(j, where, base_dir, warnings));
    } else {
      frames.push_back(parse_frame(j, where, declared ? *declared : frames.front()));
    }
  }
  return frames;
}

std::vector<SurfaceDocument> read_surface_stream(const std::string& path,
                                                 const SurfaceDocument* declared,
                                                 std::vector<std::string>* warnings) {
  return parse_surface_stream(detail::read_text(path), path, declared, folder_of(path), warnings);
}

std::string to_json(const SurfaceDocument& doc) {
  // ordered_json keeps the documented key order, which reads better than sorted keys.
  nlohmann::ordered_json surfaces = nlohmann::ordered_json::array();
  for (const SurfaceSpec& s : doc.surfaces) {
    surfaces.push_back({{"id", s.id},
                        {"vertices", vertices_json(s.triangulation)},
                        {"triangles", s.triangulation.triangles},
                        {"feature_angle", s.feature_angle},
                        {"feature_edges", s.feature_edges},
                        {"prescribed", s.prescribed}});
  }
  nlohmann::ordered_json j = {{"surfaces", surfaces}, {"step", doc.step}, {"time", doc.time}};
  return j.dump();
}

std::string to_json_frame(const SurfaceDocument& doc) {
  nlohmann::ordered_json surfaces = nlohmann::ordered_json::array();
  for (const SurfaceSpec& s : doc.surfaces)
    surfaces.push_back({{"id", s.id}, {"vertices", vertices_json(s.triangulation)}});
  nlohmann::ordered_json j = {{"surfaces", surfaces}, {"step", doc.step}, {"time", doc.time}};
  return j.dump();
}

}  // namespace ralign::io
