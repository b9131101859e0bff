// Object File Format: "OFF", the counts "vertices faces edges", the vertices
// "x y z" and the faces "3 a b c" (0-based), optionally followed by a colour
// on the face's line. The variants COFF, NOFF, STOFF, ... carry extra
// per-vertex values after x y z on each vertex line, which are ignored.
#include "formats.hpp"
#include "raw_mesh.hpp"
#include "text_scanner.hpp"

namespace ralign::io::detail {

namespace {

// [ST][C][N]OFF: the optional letters announce texture, colour and normal values.
bool is_off_keyword(std::string_view h) {
  for (std::string_view prefix : {"ST", "C", "N"}) {
    if (h.substr(0, prefix.size()) == prefix) h.remove_prefix(prefix.size());
  }
  return h == "OFF";
}

// Returns true when the variant carries extra per-vertex values.
bool read_header(TextScanner& in) {
  std::string header(in.token("OFF"));
  if (!is_off_keyword(header)) {
    in.fail("not an OFF file: expected 'OFF', got '" + header +
            "' (4OFF and nOFF are not supported)");
  }
  if (in.peek() == "BINARY") in.fail("binary OFF is not supported");
  return header != "OFF";
}

void read_face(TextScanner& in, RawMesh& raw) {
  const std::string name = "face " + std::to_string(raw.size());
  long long k = in.count("number of face vertices");
  const int line = in.line();
  if (k != 3)
    in.fail(name + " has " + std::to_string(k) + " vertices; only triangles are supported");
  const int count = static_cast<int>(raw.nodes.size());
  for (int j = 0; j < 3; ++j) {
    int v = in.index("vertex index");
    if (v < 0 || v >= count) {
      in.fail(name + " refers to vertex " + std::to_string(v) + "; the file has " +
              std::to_string(count) + " vertices");
    }
    raw.connectivity.push_back(v);
  }
  in.rest_of_line();  // an optional colour
  raw.close_element(ElementKind::Triangle, 0, line);
}

}  // namespace

RawMesh read_off(std::string_view text, const std::string& source, Warnings& /*warnings*/) {
  TextScanner in(text, source, 1, '#');
  const bool vertex_extras = read_header(in);
  long long vertices = in.count("number of vertices");
  long long faces = in.count("number of faces");
  in.integer("number of edges");
  RawMesh mesh;
  mesh.nodes.reserve(vertices);
  for (long long i = 0; i < vertices; ++i) {
    double x = in.finite("x coordinate");
    double y = in.finite("y coordinate");
    double z = in.finite("z coordinate");
    mesh.nodes.emplace_back(x, y, z);
    if (vertex_extras) in.rest_of_line();
  }
  for (long long f = 0; f < faces; ++f) read_face(in, mesh);
  return mesh;
}

}  // namespace ralign::io::detail
