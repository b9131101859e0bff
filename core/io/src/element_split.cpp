#include "element_split.hpp"

#include <array>
#include <map>
#include <unordered_map>

#include "element_types.hpp"
#include "text_scanner.hpp"

namespace ralign::io::detail {

namespace {

// An MSH 2.2 mesh element: its entity and nodes as given (-1 pads a triangle).
using CopyKey = std::array<int, 5>;

struct CopyKeyHash {
  std::size_t operator()(const CopyKey& k) const {
    std::size_t h = 0;
    for (int v : k) h = h * 1000003u ^ static_cast<std::size_t>(v);
    return h;
  }
};

CopyKey copy_key(const RawMesh& raw, std::size_t e) {
  CopyKey k{raw.entity[e], -1, -1, -1, -1};
  const int* n = raw.nodes_of(e);
  for (std::size_t j = 0; j < raw.count(e) && j < 4; ++j) k[j + 1] = n[j];
  return k;
}

FileElement other_element(const RawMesh& raw, std::size_t e) {
  FileElement f;
  f.type = raw.type[e];
  f.nodes.assign(raw.nodes_of(e), raw.nodes_of(e) + raw.count(e));
  f.position = e;
  if (!raw.tag.empty()) f.tag = raw.tag[e];
  if (!raw.entity.empty()) f.entity = raw.entity[e];
  if (!raw.physical.empty()) f.physical = raw.physical[e];
  return f;
}

void keep_gmsh_tags(const RawMesh& raw, std::size_t e, GmshExtras& gmsh) {
  if (!raw.tag.empty()) gmsh.element_tags.push_back(raw.tag[e]);
  if (!raw.entity.empty()) gmsh.element_entities.push_back(raw.entity[e]);
  if (!raw.physical.empty()) gmsh.element_physicals.push_back(raw.physical[e]);
}

void warn_left_out(const std::map<int, long long>& left_out, const RawMesh& raw, const char* noun,
                   bool kept, const std::string& source, std::vector<std::string>& warnings) {
  const bool gmsh = raw.extras.element_types == ElementTypes::Gmsh;
  const char* what = !kept  ? "ignored"
                     : gmsh ? "an MSH output keeps them"
                            : "a VTU or VTK output keeps them";
  for (const auto& [type, count] : left_out) {
    warnings.push_back(source + ": " + count_of(count, gmsh ? "element" : "cell") + " of " +
                       type_label(raw.extras.element_types, type) + " " +
                       (count == 1 ? "is" : "are") + " not part of the " + noun + "; " + what);
  }
}

}  // namespace

MeshElements split_elements(RawMesh& raw, ElementKind mesh_kind, int arity,
                            const std::string& source, std::vector<std::string>& warnings,
                            const char* noun, bool kept) {
  MeshElements m;
  MeshExtras& extras = raw.extras;
  const bool copies_possible = !raw.physical.empty();        // MSH 2.2
  std::unordered_map<CopyKey, int, CopyKeyHash> first_copy;  // -> mesh element
  std::map<int, long long> left_out;
  for (std::size_t e = 0; e < raw.size(); ++e) {
    bool mine = raw.kind[e] == mesh_kind;
    int copy_of = -1;
    if (mine && copies_possible) {
      auto [it, fresh] = first_copy.emplace(copy_key(raw, e), static_cast<int>(m.lines.size()));
      if (!fresh) mine = false, copy_of = it->second;
    }
    if (!mine) {
      extras.other_elements.push_back(other_element(raw, e));
      extras.other_elements.back().copy_of = copy_of;
      if (raw.kind[e] != mesh_kind) ++left_out[raw.type[e]];
      continue;
    }
    m.nodes.insert(m.nodes.end(), raw.nodes_of(e), raw.nodes_of(e) + arity);
    m.lines.push_back(raw.line[e]);
    keep_gmsh_tags(raw, e, extras.gmsh);
  }
  warn_left_out(left_out, raw, noun, kept, source, warnings);
  return m;
}

}  // namespace ralign::io::detail
