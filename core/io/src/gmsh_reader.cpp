// Gmsh MSH 4.1 and 2.2 ASCII. Node tags are arbitrary and map to 0-based
// indices in file order. Every element is read, whatever its type, with its
// tag, its entity and (2.2) its physical tag: the caller takes the mesh's
// own (triangles or tetrahedra) and keeps the rest for the writer, with
// $PhysicalNames, $Entities and, verbatim, the sections not read here.
// Parametric node coordinates (4.1) are read past: they no longer hold for
// a node ralign moves.
#include <algorithm>
#include <map>
#include <unordered_map>

#include "element_types.hpp"
#include "formats.hpp"
#include "ralign/errors.hpp"
#include "text_scanner.hpp"

namespace ralign::io::detail {

namespace {

struct GmshReader {
  std::string_view text;
  TextScanner in;
  MshVersion version = MshVersion::V41;
  RawMesh raw;
  std::unordered_map<long long, int> index_of_tag;
  std::map<std::pair<int, int>, int> entity_index;  // (dim, tag) -> extras.gmsh.entities

  GmshReader(std::string_view t, const std::string& source) : text(t), in(t, source) {}
  GmshExtras& gmsh() { return raw.extras.gmsh; }
};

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

// The entity (dim, tag), made when no $Entities line declared it (2.2, or a
// 4.1 file without $Entities).
int entity_for(GmshReader& r, int dim, int tag) {
  auto [it, made] =
      r.entity_index.emplace(std::make_pair(dim, tag), static_cast<int>(r.gmsh().entities.size()));
  if (made) {
    GmshEntity e;
    e.dim = dim;
    e.tag = tag;
    r.gmsh().entities.push_back(e);
  }
  return it->second;
}

// "dim tag \"name\"" a line; a name may hold spaces, and '$'.
void read_physical_names(GmshReader& r) {
  TextScanner& in = r.in;
  long long n = in.count("number of physical names");
  for (long long i = 0; i < n; ++i) {
    PhysicalName p;
    p.dim = in.index("physical dimension");
    p.tag = in.index("physical tag");
    std::string_view rest = in.rest_of_line();
    std::size_t open = rest.find('"'), close = rest.rfind('"');
    if (open == std::string_view::npos || close == open)
      in.fail("physical name of group " + std::to_string(p.tag) + " is not in double quotes");
    p.name = std::string(rest.substr(open + 1, close - open - 1));
    r.gmsh().physical_names.push_back(std::move(p));
  }
  in.expect("$EndPhysicalNames");
}

std::vector<int> read_tags(TextScanner& in, const char* count_what, const char* what) {
  std::vector<int> tags(in.count(count_what));
  for (int& t : tags) t = in.index(what);
  return tags;
}

// 4.1: points "tag x y z physicals", then curves, surfaces and volumes
// "tag box physicals bounding-entities".
void read_entities(GmshReader& r) {
  TextScanner& in = r.in;
  long long counts[4];
  for (long long& c : counts) c = in.count("number of entities");
  for (int dim = 0; dim < 4; ++dim) {
    for (long long i = 0; i < counts[dim]; ++i) {
      GmshEntity e;
      e.dim = dim;
      e.tag = in.index("entity tag");
      for (int k = 0; k < 3; ++k) e.lo[k] = in.finite("entity coordinate");
      e.hi = e.lo;
      if (dim > 0)
        for (int k = 0; k < 3; ++k) e.hi[k] = in.finite("entity coordinate");
      e.physical_tags = read_tags(in, "number of physical tags", "physical tag");
      if (dim > 0) e.bounding = read_tags(in, "number of bounding entities", "bounding entity");
      if (!r.entity_index.emplace(std::make_pair(dim, e.tag), r.gmsh().entities.size()).second)
        in.fail("entity " + std::to_string(e.tag) + " of dimension " + std::to_string(dim) +
                " appears twice");
      r.gmsh().entities.push_back(std::move(e));
    }
  }
  in.expect("$EndEntities");
}

Vec3 read_point(TextScanner& in) {
  double x = in.finite("x coordinate");
  double y = in.finite("y coordinate");
  double z = in.finite("z coordinate");
  return {x, y, z};
}

void add_node(GmshReader& r, long long tag, const Vec3& p) {
  if (!r.index_of_tag.emplace(tag, static_cast<int>(r.raw.nodes.size())).second) {
    r.in.fail("node tag " + std::to_string(tag) + " appears twice");
  }
  r.raw.nodes.push_back(p);
  r.gmsh().node_tags.push_back(tag);
}

// 4.1: entity blocks, each with its node tags first and then their coordinates.
void read_nodes_41(GmshReader& r) {
  TextScanner& in = r.in;
  long long blocks = in.count("number of node blocks");
  in.integer("number of nodes");
  in.integer("minimum node tag");
  in.integer("maximum node tag");
  for (long long b = 0; b < blocks; ++b) {
    int dim = in.index("entity dimension");
    int entity = entity_for(r, dim, in.index("entity tag"));
    bool parametric = in.integer("parametric flag") != 0;
    std::vector<long long> tags(in.count("number of nodes in block"));
    for (auto& tag : tags) tag = in.integer("node tag");
    for (long long tag : tags) {
      Vec3 p = read_point(in);
      for (int k = 0; parametric && k < dim; ++k) in.real("parametric coordinate");
      add_node(r, tag, p);
      r.gmsh().node_entities.push_back(entity);
    }
  }
  in.expect("$EndNodes");
}

// 2.2: "tag x y z" a line.
void read_nodes_22(GmshReader& r) {
  long long count = r.in.count("number of nodes");
  for (long long i = 0; i < count; ++i) {
    long long tag = r.in.integer("node tag");
    add_node(r, tag, read_point(r.in));
  }
  r.in.expect("$EndNodes");
}

// "triangle 17", "tetrahedron 17", "element 17 (2-node line)": what messages call it.
std::string element_name(int type, long long tag) {
  if (type == kGmshTriangle) return "triangle " + std::to_string(tag);
  if (type == kGmshTetrahedron) return "tetrahedron " + std::to_string(tag);
  const ElementType* t = gmsh_type(type);
  return "element " + std::to_string(tag) + " (" +
         (t ? std::string(t->name) : "Gmsh type " + std::to_string(type)) + ")";
}

// `nodes` are the element's node tags as they stand on its line.
void add_element(GmshReader& r, int type, long long tag, const std::vector<std::string_view>& nodes,
                 int entity, int physical) {
  const TextScanner& in = r.in;
  const ElementType* t = gmsh_type(type);
  if (t && nodes.size() != static_cast<std::size_t>(t->nodes)) {
    in.fail(element_name(type, tag) + " has " + std::to_string(nodes.size()) + " nodes, expected " +
            std::to_string(t->nodes));
  }
  for (std::string_view token : nodes) {
    long long node = in.integer(token, "node tag");
    auto it = r.index_of_tag.find(node);
    if (it == r.index_of_tag.end()) {
      in.fail(element_name(type, tag) + " refers to node " + std::to_string(node) +
              ", which does not exist");
    }
    r.raw.connectivity.push_back(it->second);
  }
  r.raw.close_element(gmsh_kind(type), type, in.line());
  r.raw.tag.push_back(tag);
  r.raw.entity.push_back(entity);
  if (r.version == MshVersion::V22) r.raw.physical.push_back(physical);
}

// 4.1: entity blocks of one element type, "tag node..." a line.
void read_elements_41(GmshReader& r) {
  TextScanner& in = r.in;
  long long blocks = in.count("number of element blocks");
  in.integer("number of elements");
  in.integer("minimum element tag");
  in.integer("maximum element tag");
  for (long long b = 0; b < blocks; ++b) {
    int dim = in.index("entity dimension");
    int entity = entity_for(r, dim, in.index("entity tag"));
    int type = in.index("element type");
    long long count = in.count("number of elements in block");
    for (long long i = 0; i < count; ++i) {
      long long tag = in.integer("element tag");
      add_element(r, type, tag, split_tokens(in.rest_of_line()), entity, 0);
    }
  }
  in.expect("$EndElements");
}

// 2.2's entity: the elementary tag, of its elements' dimension (-1 for a
// type the table does not know), gathering their physical tags.
int entity_22(GmshReader& r, int type, int elementary, int physical) {
  const ElementType* t = gmsh_type(type);
  const int entity = entity_for(r, t ? t->dim : -1, elementary);
  std::vector<int>& groups = r.gmsh().entities[entity].physical_tags;
  if (physical != 0 && std::find(groups.begin(), groups.end(), physical) == groups.end())
    groups.push_back(physical);
  return entity;
}

// 2.2: "tag type number-of-tags physical elementary [partitions...] node..." a line.
void read_elements_22(GmshReader& r) {
  TextScanner& in = r.in;
  long long count = in.count("number of elements");
  for (long long i = 0; i < count; ++i) {
    long long tag = in.integer("element tag");
    std::vector<std::string_view> fields = split_tokens(in.rest_of_line());
    if (fields.size() < 2)
      in.fail("element " + std::to_string(tag) + ": expected its type and tags");
    const int type = static_cast<int>(in.integer(fields[0], "element type"));
    long long tags = in.integer(fields[1], "number of tags");
    if (tags < 0 || static_cast<std::size_t>(tags) > fields.size() - 2) {
      in.fail("element " + std::to_string(tag) + ": " + std::to_string(tags) +
              " tags do not fit on its line");
    }
    auto tag_at = [&](long long k) {
      return k < tags ? static_cast<int>(in.integer(fields[2 + k], "element tag value")) : 0;
    };
    const int physical = tag_at(0);
    add_element(r, type, tag,
                std::vector<std::string_view>(fields.begin() + 2 + tags, fields.end()),
                entity_22(r, type, tag_at(1), physical), physical);
  }
  in.expect("$EndElements");
}

// A section not read here ($NodeData, $Periodic, ...), kept verbatim.
void keep_section(GmshReader& r, std::string_view name, bool before_nodes) {
  const std::size_t start = name.data() - r.text.data();
  const std::string end = "$End" + std::string(name.substr(1));
  std::string_view t;
  do {
    t = r.in.token(end.c_str());
  } while (t != end);
  const std::size_t stop = t.data() + t.size() - r.text.data();
  // CRLF becomes LF (the writer writes LF); a lone CR is whitespace to the
  // reader and stays so as a space (found by fuzzing: erased, it joined
  // "0.5\r$EndNodeData" into one token).
  std::string section;
  for (std::size_t i = start; i < stop; ++i) {
    const char c = r.text[i];
    if (c != '\r') {
      section += c;
    } else if (i + 1 >= stop || r.text[i + 1] != '\n') {
      section += ' ';
    }
  }
  (before_nodes ? r.gmsh().head_sections : r.gmsh().tail_sections).push_back(std::move(section));
}

void read_section(GmshReader& r, std::string_view section, bool& has_nodes, bool& has_elements) {
  const bool v41 = r.version == MshVersion::V41;
  if (section == "$Nodes" || section == "$Elements") {
    bool& seen = section == "$Nodes" ? has_nodes : has_elements;
    if (seen) r.in.fail("a second " + std::string(section) + " section is not supported");
    seen = true;
    if (section == "$Nodes") {
      v41 ? read_nodes_41(r) : read_nodes_22(r);
    } else {
      v41 ? read_elements_41(r) : read_elements_22(r);
    }
  } else if (section == "$PhysicalNames") {
    read_physical_names(r);
  } else if (section == "$Entities" && v41) {
    read_entities(r);
  } else if (section.size() > 1 && section.front() == '$') {
    keep_section(r, section, !has_nodes);
  } else {
    r.in.fail("expected a section such as $Nodes, got '" + std::string(section) + "'");
  }
}

}  // namespace

RawMesh read_gmsh(std::string_view text, const std::string& source, Warnings& /*warnings*/) {
  GmshReader r(text, source);
  r.version = read_format(r.in);
  r.gmsh().version = r.gmsh().sections_version = r.version;
  r.raw.extras.element_types = ElementTypes::Gmsh;
  bool has_nodes = false, has_elements = false;
  while (!r.in.at_end()) read_section(r, r.in.token("section"), has_nodes, has_elements);
  if (!has_nodes) throw MeshError(source + ": no $Nodes section");
  if (!has_elements) throw MeshError(source + ": no $Elements section");
  return std::move(r.raw);
}

}  // namespace ralign::io::detail
