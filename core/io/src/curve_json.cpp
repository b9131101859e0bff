// The curve document in JSON: the types are checked here, field by field,
// so that a message names the curve and the field; the semantics (point
// counts, index ranges, unique ids, ...) are check_curves' job.
#include "ralign/io/curve_json.hpp"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "json_support.hpp"
#include "ralign/errors.hpp"

namespace ralign::io {

namespace {

using detail::fits;
using nlohmann::json;

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw CurveError(where + ": " + what);
}

// "curve 'wing'" when the curve has a usable id, else "curve 3" (its index).
std::string curve_name(const json& curve, std::size_t index) {
  auto id = curve.find("id");
  if (id != curve.end() && id->is_string() && !id->get_ref<const std::string&>().empty()) {
    return "curve '" + id->get<std::string>() + "'";
  }
  return "curve " + std::to_string(index);
}

// A point [x, y], or [x, y, z] (z checked against the plane by check_in_plane).
Vec3 parse_point(const json& p, const std::string& where, bool& has_z) {
  if (!p.is_array()) fail(where, "not an array [x, y]");
  if (p.size() != 2 && p.size() != 3) {
    fail(where, "has " + std::to_string(p.size()) + " coordinates, expected [x, y] or [x, y, z]");
  }
  static const char* const kNames[] = {"x", "y", "z"};
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!p[k].is_number()) fail(where, std::string(kNames[k]) + " is not a number");
  }
  has_z = p.size() == 3;
  return {p[0].get<double>(), p[1].get<double>(), has_z ? p[2].get<double>() : 0.0};
}

// The points, and which were given with a z.
struct ParsedPoints {
  std::vector<Vec2> xy;
  std::vector<std::pair<std::size_t, double>> z;
};

ParsedPoints parse_points(const json& curve, const std::string& where) {
  auto points = curve.find("points");
  if (points == curve.end()) fail(where, "missing \"points\"");
  if (!points->is_array()) fail(where, "points is not an array");
  ParsedPoints result;
  for (std::size_t i = 0; i < points->size(); ++i) {
    bool has_z = false;
    const Vec3 p = parse_point((*points)[i], where + " point " + std::to_string(i), has_z);
    result.xy.push_back(p.head<2>());
    if (has_z) result.z.emplace_back(i, p.z());
  }
  return result;
}

// Curve points are in the curve's plane, in its coordinates. A z is taken
// only where it says nothing new: the plane is z = c (normal along z) and
// the point lies in it. Otherwise the point is refused, never flattened.
void check_in_plane(const ParsedPoints& points, const CurvePlane& plane, const std::string& where) {
  if (points.z.empty()) return;
  const Vec3 n = plane.normal.normalized();
  const bool horizontal = n.x() == 0 && n.y() == 0;
  for (const auto& [i, z] : points.z) {
    const std::string at = where + " point " + std::to_string(i);
    if (!horizontal)
      fail(at,
           "has a z, but the curve's plane is not z = c: give [x, y] in the plane's own "
           "axes (docs/formats.md)");
    const double off = std::abs(z - plane.origin.z());
    const double scale = 1 + points.xy[i].cwiseAbs().maxCoeff() + std::abs(z);
    if (!(off <= 1e-9 * scale)) {
      std::ostringstream m;
      m << "is " << off << " off the curve's plane z = " << plane.origin.z()
        << ": points are given in the curve's plane, [x, y] (a curve in space on a surface is "
           "not supported; docs/formats.md)";
      fail(at, m.str());
    }
  }
}

std::vector<int> parse_indices(const json& curve, const char* key, const std::string& where) {
  auto list = curve.find(key);
  if (list == curve.end()) return {};
  if (!list->is_array()) fail(where, std::string(key) + " is not an array of point indices");
  std::vector<int> result;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const json& v = (*list)[i];
    const std::string field = std::string(key) + "[" + std::to_string(i) + "]";
    if (!v.is_number_integer()) fail(where, field + " is not an integer");
    if (!fits(v, INT_MIN, INT_MAX)) fail(where, field + " = " + v.dump() + " is out of range");
    result.push_back(v.get<int>());
  }
  return result;
}

Vec3 parse_vec3(const json& j, const std::string& where, const char* name) {
  if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() || !j[2].is_number())
    fail(where, std::string("plane ") + name + " is not 3 numbers");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

// "plane": {"origin": [x, y, z], "normal": [nx, ny, nz]}; both optional.
CurvePlane parse_plane(const json& owner, const std::string& where, const CurvePlane& fallback) {
  auto p = owner.find("plane");
  if (p == owner.end()) return fallback;
  if (!p->is_object()) fail(where, "plane is not an object with origin and normal");
  CurvePlane plane;
  if (auto o = p->find("origin"); o != p->end()) plane.origin = parse_vec3(*o, where, "origin");
  if (auto n = p->find("normal"); n != p->end()) plane.normal = parse_vec3(*n, where, "normal");
  if (!plane.origin.allFinite() || !plane.normal.allFinite() || plane.normal.norm() == 0)
    fail(where, "plane normal is zero or not finite");
  return plane;
}

CurveSpec parse_curve(const json& curve, std::size_t index, const std::string& source,
                      const CurvePlane& doc_plane) {
  if (!curve.is_object()) fail(source, "curve " + std::to_string(index) + " is not an object");
  const std::string where = source + ": " + curve_name(curve, index);
  CurveSpec spec;
  if (auto id = curve.find("id"); id != curve.end()) {
    if (!id->is_string()) fail(where, "id is not a string");
    spec.id = id->get<std::string>();
  }
  const ParsedPoints points = parse_points(curve, where);
  spec.points = points.xy;
  if (auto closed = curve.find("closed"); closed != curve.end()) {
    if (!closed->is_boolean()) fail(where, "closed is not true or false");
    spec.closed = closed->get<bool>();
  }
  spec.corners = parse_indices(curve, "corners", where);
  spec.prescribed = parse_indices(curve, "prescribed", where);
  spec.plane = parse_plane(curve, where, doc_plane);
  check_in_plane(points, spec.plane, where);
  return spec;
}

CurveDocument parse_document(const json& j, const std::string& source) {
  if (!j.is_object()) fail(source, "a curve document is a JSON object with \"curves\"");
  auto curves = j.find("curves");
  if (curves == j.end()) fail(source, "missing \"curves\"");
  if (!curves->is_array()) fail(source, "\"curves\" is not an array");
  CurveDocument doc;
  const CurvePlane plane = parse_plane(j, source, CurvePlane{});
  for (std::size_t i = 0; i < curves->size(); ++i)
    doc.curves.push_back(parse_curve((*curves)[i], i, source, plane));
  detail::parse_step_and_time<CurveError>(j, source, doc);
  return doc;  // unknown keys: ignored
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CurveError("cannot open " + path + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

CurveDocument parse_curve_document(const std::string& json_text, const std::string& source) {
  const json j = detail::parse_json<CurveError>(json_text, source);
  CurveDocument doc = parse_document(j, source);
  try {
    check_curves(doc.curves);
  } catch (const CurveError& e) {
    fail(source, e.what());
  }
  return doc;
}

CurveDocument read_curve_document(const std::string& path) {
  return parse_curve_document(read_text(path), path);
}

std::vector<CurveDocument> parse_curve_stream(const std::string& text, const std::string& source) {
  std::vector<CurveDocument> docs;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    docs.push_back(parse_curve_document(line, source + ":" + std::to_string(number)));
  }
  return docs;
}

std::vector<CurveDocument> read_curve_stream(const std::string& path) {
  return parse_curve_stream(read_text(path), path);
}

std::string to_json(const CurveDocument& doc) {
  // ordered_json keeps the README's key order, which reads better than sorted keys.
  nlohmann::ordered_json curves = nlohmann::ordered_json::array();
  for (const CurveSpec& c : doc.curves) {
    nlohmann::ordered_json points = nlohmann::ordered_json::array();
    for (const Vec2& p : c.points) points.push_back({p.x(), p.y()});
    nlohmann::ordered_json curve = {{"id", c.id},
                                    {"points", points},
                                    {"closed", c.closed},
                                    {"corners", c.corners},
                                    {"prescribed", c.prescribed}};
    if (!(c.plane == CurvePlane{})) {
      const Vec3 &o = c.plane.origin, &n = c.plane.normal;
      curve["plane"] = {{"origin", {o.x(), o.y(), o.z()}}, {"normal", {n.x(), n.y(), n.z()}}};
    }
    curves.push_back(curve);
  }
  nlohmann::ordered_json j = {{"curves", curves}, {"step", doc.step}, {"time", doc.time}};
  return j.dump();
}

}  // namespace ralign::io
