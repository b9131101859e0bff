// STL, ASCII ("solid ... facet normal ... outer loop, vertex x y z three
// times, endloop endfacet ... endsolid", several solids in a row) and
// binary (an 80-byte header, a facet count, 50 bytes a facet: a normal,
// three corners as float32, an attribute). STL gives each facet its own
// corners: corners at exactly the same coordinates become one vertex (-0
// and 0 alike), numbered by first appearance. The normals are not read:
// orientation comes from the vertex order, which orient_surface makes
// consistent.
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>

#include "formats.hpp"
#include "ralign/errors.hpp"
#include "text_scanner.hpp"

namespace ralign::io::detail {

namespace {

constexpr std::size_t kHeader = 84, kFacet = 50;

struct PointHash {
  std::size_t operator()(const Vec3& p) const {
    std::size_t h = 0;
    for (int k = 0; k < 3; ++k) {
      double x = p[k] == 0.0 ? 0.0 : p[k];  // -0 and 0 are one position
      std::uint64_t b;
      std::memcpy(&b, &x, sizeof b);
      h = h * 1000003u ^ std::hash<std::uint64_t>()(b);
    }
    return h;
  }
};

// Merges coincident corners into shared vertices as facets arrive.
class CornerMerger {
 public:
  explicit CornerMerger(RawMesh& raw) : raw_(raw) {}
  void add(const Vec3& p) {
    auto [it, inserted] = index_.emplace(p, static_cast<int>(raw_.nodes.size()));
    if (inserted) raw_.nodes.push_back(p);
    raw_.connectivity.push_back(it->second);
  }

 private:
  RawMesh& raw_;
  std::unordered_map<Vec3, int, PointHash> index_;  // Vec3 == compares values: -0 == 0
};

bool is_binary(std::string_view bytes) {
  if (bytes.size() < kHeader) return false;
  std::uint32_t n;
  std::memcpy(&n, bytes.data() + 80, 4);
  return bytes.size() == kHeader + kFacet * static_cast<std::uint64_t>(n);
}

float float_at(std::string_view bytes, std::size_t offset) {
  float f;
  std::memcpy(&f, bytes.data() + offset, 4);  // STL is little-endian, as this machine
  return f;
}

RawMesh read_binary(std::string_view bytes, const std::string& source) {
  std::uint32_t n;
  std::memcpy(&n, bytes.data() + 80, 4);
  RawMesh raw;
  CornerMerger merge(raw);
  for (std::uint32_t f = 0; f < n; ++f) {
    const std::size_t at = kHeader + kFacet * static_cast<std::size_t>(f);
    for (int c = 0; c < 3; ++c) {
      Vec3 p;
      for (int k = 0; k < 3; ++k) p[k] = float_at(bytes, at + 12 + 12 * c + 4 * k);
      if (!p.allFinite()) {
        throw MeshError(source + ": facet " + std::to_string(f) + " (byte " + std::to_string(at) +
                        "): corner " + std::to_string(c) + " has a coordinate that is not finite");
      }
      merge.add(p);
    }
    raw.close_element(ElementKind::Triangle, 0, 0);
  }
  return raw;
}

// Keywords compare case-insensitively: some writers shout (SOLID, FACET).
bool keyword_equal(std::string_view token, const char* word) {
  if (token.size() != std::strlen(word)) return false;
  for (std::size_t i = 0; i < token.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(token[i])) != word[i]) return false;
  return true;
}

bool keyword(TextScanner& in, const char* word) { return keyword_equal(in.peek(), word); }

void expect_word(TextScanner& in, const char* word) {
  std::string_view t = in.token(word);
  if (!keyword_equal(t, word))
    in.fail(std::string("expected ") + word + ", got '" + std::string(t) + "'");
}

void read_facet(TextScanner& in, CornerMerger& merge, RawMesh& raw) {
  const int line = in.line();
  expect_word(in, "normal");
  for (int k = 0; k < 3; ++k) in.real("normal component");  // not used: see the file comment
  expect_word(in, "outer");
  expect_word(in, "loop");
  for (int c = 0; c < 3; ++c) {
    expect_word(in, "vertex");
    double x = in.finite("x coordinate");
    double y = in.finite("y coordinate");
    double z = in.finite("z coordinate");
    merge.add({x, y, z});
  }
  expect_word(in, "endloop");
  expect_word(in, "endfacet");
  raw.close_element(ElementKind::Triangle, 0, line);
}

RawMesh read_ascii(std::string_view text, const std::string& source) {
  TextScanner in(text, source);
  RawMesh raw;
  CornerMerger merge(raw);
  while (!in.at_end()) {
    expect_word(in, "solid");
    in.rest_of_line();  // the solid's name
    while (!keyword(in, "endsolid")) {
      expect_word(in, "facet");
      read_facet(in, merge, raw);
    }
    in.token("endsolid");
    in.rest_of_line();
  }
  return raw;
}

}  // namespace

RawMesh read_stl(std::string_view bytes, const std::string& source) {
  if (is_binary(bytes)) return read_binary(bytes, source);
  std::size_t start = bytes.find_first_not_of(" \t\r\n");
  if (start != std::string_view::npos && keyword_equal(bytes.substr(start, 5), "solid"))
    return read_ascii(bytes, source);
  if (bytes.size() < kHeader) {
    throw MeshError(source + ": not an STL file: " + std::to_string(bytes.size()) +
                    " bytes, too short for binary STL, and no 'solid' for ASCII STL");
  }
  std::uint32_t n;
  std::memcpy(&n, bytes.data() + 80, 4);
  throw MeshError(
      source + ": not an STL file: binary STL with " + std::to_string(n) + " facets has " +
      std::to_string(kHeader + kFacet * static_cast<std::uint64_t>(n)) + " bytes, the file has " +
      std::to_string(bytes.size()) + ", and it does not start with 'solid' for ASCII STL");
}

}  // namespace ralign::io::detail
