// Wavefront OBJ: "v x y [z]" vertices and "f a b c" triangles, where a vertex
// reference may be "a", "a/t", "a//n" or "a/t/n" and a negative reference
// counts back from the latest vertex. A face with more than 3 vertices is
// refused rather than split, since splitting would invent edges the user did
// not make. Every other line (vt, vn, g, o, s, usemtl, l, ...) is ignored.
#include <string>

#include "formats.hpp"
#include "raw_mesh.hpp"
#include "text_scanner.hpp"

namespace ralign::io::detail {

namespace {

void add_vertex(const std::vector<std::string_view>& tokens, const TextScanner& in, RawMesh& raw) {
  if (tokens.size() < 3) in.fail("a vertex needs at least x and y");
  double x = in.finite(tokens[1], "x coordinate");
  double y = in.finite(tokens[2], "y coordinate");
  double z = tokens.size() > 3 ? in.finite(tokens[3], "z coordinate") : 0.0;
  raw.nodes.emplace_back(x, y, z);
}

int vertex_index(std::string_view ref, const TextScanner& in, int count) {
  long long v = in.integer(ref.substr(0, ref.find('/')), "vertex index");
  if (v == 0) in.fail("vertex index 0 is invalid (OBJ counts from 1)");
  long long i = v > 0 ? v - 1 : count + v;
  if (i < 0 || i >= count) {
    in.fail("face refers to vertex " + std::to_string(v) + ", but " + std::to_string(count) +
            " vertices are defined before this line");
  }
  return static_cast<int>(i);
}

void add_face(const std::vector<std::string_view>& tokens, const TextScanner& in, RawMesh& raw) {
  const std::size_t n = tokens.size() - 1;
  if (n != 3) {
    in.fail("face " + std::to_string(raw.size()) + " has " + std::to_string(n) +
            " vertices; only triangles are supported");
  }
  const int count = static_cast<int>(raw.nodes.size());
  for (int k = 0; k < 3; ++k) raw.connectivity.push_back(vertex_index(tokens[k + 1], in, count));
  raw.close_element(ElementKind::Triangle, 0, in.line());
}

}  // namespace

RawMesh read_obj(std::string_view text, const std::string& source, Warnings& /*warnings*/) {
  TextScanner in(text, source, 1, '#');
  RawMesh mesh;
  while (!in.eof()) {
    std::vector<std::string_view> tokens = split_tokens(in.rest_of_line());
    if (tokens.empty()) continue;
    if (tokens[0] == "v") {
      add_vertex(tokens, in, mesh);
    } else if (tokens[0] == "f") {
      add_face(tokens, in, mesh);
    }
  }
  return mesh;
}

}  // namespace ralign::io::detail
