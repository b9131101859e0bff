// Gmsh MSH 4.1 and 2.2 ASCII. Node tags are arbitrary and map to 0-based
// indices in file order; element type 2 (3-node triangle) is read, every
// other element type is skipped with one warning a type.
#include <map>
#include <unordered_map>

#include "formats.hpp"
#include "ralign/errors.hpp"
#include "text_scanner.hpp"

namespace ralign::io::detail {

namespace {

constexpr int kTriangle = 2;

enum class MshVersion { V22, V41 };

struct GmshMesh {
  Mesh mesh;
  std::unordered_map<long long, int> index_of_tag;
  std::map<int, long long> skipped;  // element type -> count
};

const char* element_name(int type) {
  static const std::map<int, const char*> kNames = {
      {1, "2-node line"},       {3, "4-node quadrangle"}, {4, "4-node tetrahedron"},
      {5, "8-node hexahedron"}, {6, "6-node prism"},      {7, "5-node pyramid"},
      {8, "3-node line"},       {9, "6-node triangle"},   {15, "point"},
      {16, "8-node quadrangle"}};
  auto it = kNames.find(type);
  return it == kNames.end() ? "element" : it->second;
}

MshVersion read_format(TextScanner& in) {
  std::string_view first = in.token("$MeshFormat");
  if (first == "$NOD") in.fail("MSH 1.0 is not supported; save the mesh as MSH 4.1 or 2.2 ASCII");
  if (first != "$MeshFormat")
    in.fail("not a Gmsh MSH file: expected $MeshFormat, got '" + std::string(first) + "'");
  std::string version(in.token("MSH version"));
  long long file_type = in.integer("file type");
  in.integer("data size");
  if (file_type != 0) {
    in.fail("binary MSH is not supported; save the mesh as ASCII (Gmsh: Mesh.Binary = 0)");
  }
  MshVersion v;
  if (version == "4.1") {
    v = MshVersion::V41;
  } else if (version == "2" || version.rfind("2.", 0) == 0) {
    v = MshVersion::V22;  // 2.0, 2.1 and 2.2 share the ASCII layout
  } else {
    in.fail("MSH version " + version + " is not supported (only 4.1 and 2.2 ASCII)");
  }
  in.expect("$EndMeshFormat");
  return v;
}

Vec3 read_point(TextScanner& in) {
  double x = in.finite("x coordinate");
  double y = in.finite("y coordinate");
  double z = in.finite("z coordinate");
  return {x, y, z};
}

void add_node(GmshMesh& g, long long tag, const Vec3& p, const TextScanner& in) {
  if (!g.index_of_tag.emplace(tag, g.mesh.num_nodes()).second) {
    in.fail("node tag " + std::to_string(tag) + " appears twice");
  }
  g.mesh.nodes.push_back(p);
}

// `nodes` are the element's node tags as they stand on its line.
void add_element(GmshMesh& g, int type, long long tag, const std::vector<std::string_view>& nodes,
                 const TextScanner& in) {
  if (type != kTriangle) {
    ++g.skipped[type];
    return;
  }
  const std::string name = "triangle " + std::to_string(tag);
  if (nodes.size() != 3) {
    in.fail(name + " has " + std::to_string(nodes.size()) + " nodes, expected 3");
  }
  Triangle t;
  for (int k = 0; k < 3; ++k) {
    long long node = in.integer(nodes[k], "node tag");
    auto it = g.index_of_tag.find(node);
    if (it == g.index_of_tag.end()) {
      in.fail(name + " refers to node " + std::to_string(node) + ", which does not exist");
    }
    t[k] = it->second;
  }
  g.mesh.triangles.push_back(t);
}

// 4.1: entity blocks, each with its node tags first and then their coordinates.
void read_nodes_41(TextScanner& in, GmshMesh& g) {
  long long blocks = in.count("number of node blocks");
  in.integer("number of nodes");
  in.integer("minimum node tag");
  in.integer("maximum node tag");
  for (long long b = 0; b < blocks; ++b) {
    long long dim = in.integer("entity dimension");
    in.integer("entity tag");
    bool parametric = in.integer("parametric flag") != 0;
    std::vector<long long> tags(in.count("number of nodes in block"));
    for (auto& tag : tags) tag = in.integer("node tag");
    for (long long tag : tags) {
      Vec3 p = read_point(in);
      for (long long k = 0; parametric && k < dim; ++k) in.real("parametric coordinate");
      add_node(g, tag, p, in);
    }
  }
  in.expect("$EndNodes");
}

// 2.2: "tag x y z" a line.
void read_nodes_22(TextScanner& in, GmshMesh& g) {
  long long count = in.count("number of nodes");
  for (long long i = 0; i < count; ++i) {
    long long tag = in.integer("node tag");
    add_node(g, tag, read_point(in), in);
  }
  in.expect("$EndNodes");
}

// 4.1: entity blocks of one element type, "tag node..." a line.
void read_elements_41(TextScanner& in, GmshMesh& g) {
  long long blocks = in.count("number of element blocks");
  in.integer("number of elements");
  in.integer("minimum element tag");
  in.integer("maximum element tag");
  for (long long b = 0; b < blocks; ++b) {
    in.integer("entity dimension");
    in.integer("entity tag");
    int type = in.index("element type");
    long long count = in.count("number of elements in block");
    for (long long i = 0; i < count; ++i) {
      long long tag = in.integer("element tag");
      add_element(g, type, tag, split_tokens(in.rest_of_line()), in);
    }
  }
  in.expect("$EndElements");
}

// 2.2: "tag type number-of-tags tag... node..." a line.
void read_elements_22(TextScanner& in, GmshMesh& g) {
  long long count = in.count("number of elements");
  for (long long i = 0; i < count; ++i) {
    long long tag = in.integer("element tag");
    std::vector<std::string_view> fields = split_tokens(in.rest_of_line());
    if (fields.size() < 2)
      in.fail("element " + std::to_string(tag) + ": expected its type and tags");
    auto type = static_cast<int>(in.integer(fields[0], "element type"));
    long long tags = in.integer(fields[1], "number of tags");
    if (tags < 0 || static_cast<std::size_t>(tags) > fields.size() - 2) {
      in.fail("element " + std::to_string(tag) + ": " + std::to_string(tags) +
              " tags do not fit on its line");
    }
    add_element(g, type, tag,
                std::vector<std::string_view>(fields.begin() + 2 + tags, fields.end()), in);
  }
  in.expect("$EndElements");
}

// $PhysicalNames, $Entities, $NodeData, ...: not needed for the mesh.
void skip_section(TextScanner& in, std::string_view name) {
  const std::string end = "$End" + std::string(name.substr(1));
  while (in.token(end.c_str()) != end) {
  }
}

void warn_skipped(const GmshMesh& g, const std::string& source, Warnings& warnings) {
  for (const auto& [type, count] : g.skipped) {
    warnings.push_back(source + ": skipped " + count_of(count, "element") + " of Gmsh type " +
                       std::to_string(type) + " (" + element_name(type) +
                       "); only 3-node triangles (type 2) are read");
  }
}

}  // namespace

Mesh read_gmsh(std::string_view text, const std::string& source, Warnings& warnings) {
  TextScanner in(text, source);
  GmshMesh g;
  const MshVersion version = read_format(in);
  bool has_nodes = false, has_elements = false;
  while (!in.at_end()) {
    std::string_view section = in.token("section");
    if (section == "$Nodes" || section == "$Elements") {
      bool& seen = section == "$Nodes" ? has_nodes : has_elements;
      if (seen) in.fail("a second " + std::string(section) + " section is not supported");
      seen = true;
      if (section == "$Nodes") {
        version == MshVersion::V41 ? read_nodes_41(in, g) : read_nodes_22(in, g);
      } else {
        version == MshVersion::V41 ? read_elements_41(in, g) : read_elements_22(in, g);
      }
    } else if (section.size() > 1 && section.front() == '$') {
      skip_section(in, section);
    } else {
      in.fail("expected a section such as $Nodes, got '" + std::string(section) + "'");
    }
  }
  if (!has_nodes) throw MeshError(source + ": no $Nodes section");
  if (!has_elements) throw MeshError(source + ": no $Elements section");
  warn_skipped(g, source, warnings);
  return std::move(g.mesh);
}

}  // namespace ralign::io::detail
