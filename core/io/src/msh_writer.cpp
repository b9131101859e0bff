// Gmsh MSH ASCII, in the version the extras say (4.1 for a mesh that did
// not come from an MSH file). What the file had comes back: physical names,
// entities with their physical tags (4.1) or each element's physical and
// elementary tags (2.2), node and element tags, the other elements at
// their places, the sections not read. What ralign changed is said here:
// nodes are where the mesh has them, entity boxes are recomputed from
// them, parametric coordinates are not written (they no longer hold).
//
// Without Gmsh extras: one entity of the mesh's dimension (tag 1) holding
// every node (tags 1..N in mesh order) and every element (tags 1..F).
#include <algorithm>
#include <limits>
#include <map>
#include <sstream>

#include "element_types.hpp"
#include "formats.hpp"

namespace ralign::io::detail {

namespace {

// Everything the two versions need, resolved once: every element's entity
// and tag, every node's entity and tag.
struct MshPlan {
  const OutputMesh& mesh;
  const MeshExtras& extras;
  const GmshExtras& g;
  std::vector<FileSlot> order;
  std::vector<GmshEntity> entities;  // the extras', and the default one when needed
  int default_entity = -1;
  std::vector<int> element_entity;  // a mesh element
  std::vector<int> node_entity;
  std::vector<long long> element_tag, node_tag;
  long long next_element_tag = 1;  // for 2.2's copies of an element in several groups

  MshPlan(const OutputMesh& m, const MeshExtras& x)
      : mesh(m),
        extras(x),
        g(x.gmsh),
        order(file_order(m.count(), x, x.element_types == ElementTypes::Gmsh)),
        entities(x.gmsh.entities) {}

  const FileElement& other(std::size_t k) const { return extras.other_elements[k]; }
};

int default_entity(MshPlan& p) {
  if (p.default_entity >= 0) return p.default_entity;
  GmshEntity e;
  e.dim = p.mesh.dim();
  e.tag = 1;
  for (const GmshEntity& x : p.entities)
    if (x.dim == e.dim) e.tag = std::max(e.tag, x.tag + 1);
  p.entities.push_back(e);
  return p.default_entity = static_cast<int>(p.entities.size()) - 1;
}

int slot_entity(const MshPlan& p, const FileSlot& s) {
  return s.other ? p.other(s.index).entity : p.element_entity[s.index];
}

int slot_type(const MshPlan& p, const FileSlot& s) {
  return s.other ? p.other(s.index).type : p.mesh.gmsh_type();
}

// A node with no block of its own (a 2.2 file has none) goes with the
// entity of the lowest-dimensional element that holds it, as a boundary
// node belongs to its boundary curve; a node in no element with the mesh's
// first element.
void derive_node_entities(MshPlan& p) {
  std::vector<int> dim(p.mesh.nodes.size(), std::numeric_limits<int>::max());
  for (const FileSlot& s : p.order) {
    const int e = slot_entity(p, s);
    const int d = p.entities[e].dim;
    if (d < 0) continue;
    auto visit = [&](int n) {
      if (d < dim[n]) dim[n] = d, p.node_entity[n] = e;
    };
    if (s.other) {
      for (int n : p.other(s.index).nodes) visit(n);
    } else {
      for (int k = 0; k < p.mesh.arity; ++k) visit(p.mesh.cell(s.index)[k]);
    }
  }
  for (int& e : p.node_entity)
    if (e < 0) e = p.element_entity.empty() ? default_entity(p) : p.element_entity.front();
}

void resolve_entities(MshPlan& p) {
  const std::size_t n = p.mesh.count();
  p.element_entity.assign(n, -1);
  for (std::size_t e = 0; e < n; ++e) {
    const int x = p.g.element_entities.empty() ? -1 : p.g.element_entities[e];
    p.element_entity[e] = x >= 0 ? x : default_entity(p);
  }
  p.node_entity.assign(p.mesh.nodes.size(), -1);
  if (!p.g.node_entities.empty()) {
    for (std::size_t i = 0; i < p.node_entity.size(); ++i) p.node_entity[i] = p.g.node_entities[i];
  }
  if (std::find(p.node_entity.begin(), p.node_entity.end(), -1) != p.node_entity.end())
    derive_node_entities(p);
}

void resolve_tags(MshPlan& p) {
  p.node_tag.resize(p.mesh.nodes.size());
  for (std::size_t i = 0; i < p.node_tag.size(); ++i)
    p.node_tag[i] = p.g.node_tags.empty() ? static_cast<long long>(i) + 1 : p.g.node_tags[i];
  long long max_tag = 0;
  for (const FileSlot& s : p.order)
    if (s.other) max_tag = std::max(max_tag, p.other(s.index).tag);
  for (long long t : p.g.element_tags) max_tag = std::max(max_tag, t);
  p.element_tag.resize(p.mesh.count());
  long long next = max_tag + 1;
  for (std::size_t e = 0; e < p.element_tag.size(); ++e)
    p.element_tag[e] = p.g.element_tags.empty() ? next++ : p.g.element_tags[e];
  p.next_element_tag = std::max(next, max_tag + 1);
}

// 4.1 entity tags are positive; a 2.2 elementary tag 0 gets a free one.
void positive_entity_tags(MshPlan& p) {
  std::map<int, int> max_tag;
  for (const GmshEntity& e : p.entities) max_tag[e.dim] = std::max(max_tag[e.dim], e.tag);
  for (GmshEntity& e : p.entities)
    if (e.tag <= 0) e.tag = ++max_tag[e.dim];
}

// Boxes of the entities from the nodes as they are now; a point entity's
// position is its node's.
void recompute_boxes(MshPlan& p) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Vec3> lo(p.entities.size(), Vec3::Constant(inf));
  std::vector<Vec3> hi(p.entities.size(), Vec3::Constant(-inf));
  auto add = [&](int e, int n) {
    lo[e] = lo[e].cwiseMin(p.mesh.nodes[n]);
    hi[e] = hi[e].cwiseMax(p.mesh.nodes[n]);
  };
  for (std::size_t i = 0; i < p.node_entity.size(); ++i) add(p.node_entity[i], static_cast<int>(i));
  for (const FileSlot& s : p.order) {
    const int e = slot_entity(p, s);
    if (s.other) {
      for (int n : p.other(s.index).nodes) add(e, n);
    } else {
      for (int k = 0; k < p.mesh.arity; ++k) add(e, p.mesh.cell(s.index)[k]);
    }
  }
  for (std::size_t e = 0; e < p.entities.size(); ++e) {
    if (lo[e].x() > hi[e].x()) continue;  // no node: the box as read
    p.entities[e].lo = lo[e];
    p.entities[e].hi = hi[e];
  }
}

void write_ints(std::ostream& out, const std::vector<int>& v) {
  out << ' ' << v.size();
  for (int x : v) out << ' ' << x;
}

void write_physical_names(std::ostream& out, const GmshExtras& g) {
  if (g.physical_names.empty()) return;
  out << "$PhysicalNames\n" << g.physical_names.size() << '\n';
  for (const PhysicalName& n : g.physical_names)
    out << n.dim << ' ' << n.tag << " \"" << n.name << "\"\n";
  out << "$EndPhysicalNames\n";
}

void write_sections(std::ostream& out, const std::vector<std::string>& sections) {
  for (const std::string& s : sections) out << s << '\n';
}

// --- 4.1 ---

void write_entities_41(std::ostream& out, const MshPlan& p) {
  std::size_t count[4] = {0, 0, 0, 0};
  for (const GmshEntity& e : p.entities)
    if (e.dim >= 0 && e.dim <= 3) ++count[e.dim];
  out << "$Entities\n" << count[0] << ' ' << count[1] << ' ' << count[2] << ' ' << count[3] << '\n';
  for (int dim = 0; dim <= 3; ++dim) {
    for (const GmshEntity& e : p.entities) {
      if (e.dim != dim) continue;
      out << e.tag << ' ' << e.lo.x() << ' ' << e.lo.y() << ' ' << e.lo.z();
      if (dim > 0) out << ' ' << e.hi.x() << ' ' << e.hi.y() << ' ' << e.hi.z();
      write_ints(out, e.physical_tags);
      if (dim > 0) write_ints(out, e.bounding);
      out << '\n';
    }
  }
  out << "$EndEntities\n";
}

// Runs of consecutive nodes in one entity are the blocks: node order is kept.
void write_nodes_41(std::ostream& out, const MshPlan& p) {
  const std::size_t n = p.mesh.nodes.size();
  std::vector<std::size_t> starts;
  for (std::size_t i = 0; i < n; ++i)
    if (i == 0 || p.node_entity[i] != p.node_entity[i - 1]) starts.push_back(i);
  starts.push_back(n);
  long long lo = n ? *std::min_element(p.node_tag.begin(), p.node_tag.end()) : 0;
  long long hi = n ? *std::max_element(p.node_tag.begin(), p.node_tag.end()) : 0;
  out << "$Nodes\n" << starts.size() - 1 << ' ' << n << ' ' << lo << ' ' << hi << '\n';
  for (std::size_t b = 0; b + 1 < starts.size(); ++b) {
    const GmshEntity& e = p.entities[p.node_entity[starts[b]]];
    out << e.dim << ' ' << e.tag << " 0 " << starts[b + 1] - starts[b] << '\n';
    for (std::size_t i = starts[b]; i < starts[b + 1]; ++i) out << p.node_tag[i] << '\n';
    for (std::size_t i = starts[b]; i < starts[b + 1]; ++i) {
      const Vec3& x = p.mesh.nodes[i];
      out << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
    }
  }
  out << "$EndNodes\n";
}

void write_element_line(std::ostream& out, const MshPlan& p, const FileSlot& s) {
  if (s.other) {
    const FileElement& e = p.other(s.index);
    out << e.tag;
    for (int n : e.nodes) out << ' ' << p.node_tag[n];
  } else {
    out << p.element_tag[s.index];
    for (int k = 0; k < p.mesh.arity; ++k) out << ' ' << p.node_tag[p.mesh.cell(s.index)[k]];
  }
  out << '\n';
}

// Runs of consecutive elements of one entity and type are the blocks. An
// element of an entity of unknown dimension (an MSH 2.2 type Gmsh's table
// here does not know) has no place in 4.1 and is left out, and so are 2.2's
// copies of an element for its other groups (the entity holds the groups).
void write_elements_41(std::ostream& out, const MshPlan& p) {
  std::vector<FileSlot> kept;
  for (const FileSlot& s : p.order) {
    if (s.other && p.other(s.index).copy_of >= 0) continue;
    if (p.entities[slot_entity(p, s)].dim >= 0) kept.push_back(s);
  }
  std::vector<std::size_t> starts;
  long long lo = std::numeric_limits<long long>::max(), hi = std::numeric_limits<long long>::min();
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const long long tag = kept[i].other ? p.other(kept[i].index).tag : p.element_tag[kept[i].index];
    lo = std::min(lo, tag);
    hi = std::max(hi, tag);
    if (i == 0 || slot_entity(p, kept[i]) != slot_entity(p, kept[i - 1]) ||
        slot_type(p, kept[i]) != slot_type(p, kept[i - 1]))
      starts.push_back(i);
  }
  starts.push_back(kept.size());
  if (kept.empty()) lo = hi = 0;
  out << "$Elements\n" << starts.size() - 1 << ' ' << kept.size() << ' ' << lo << ' ' << hi << '\n';
  for (std::size_t b = 0; b + 1 < starts.size(); ++b) {
    const FileSlot& first = kept[starts[b]];
    const GmshEntity& e = p.entities[slot_entity(p, first)];
    out << e.dim << ' ' << e.tag << ' ' << slot_type(p, first) << ' ' << starts[b + 1] - starts[b]
        << '\n';
    for (std::size_t i = starts[b]; i < starts[b + 1]; ++i) write_element_line(out, p, kept[i]);
  }
  out << "$EndElements\n";
}

// --- 2.2 ---

void write_nodes_22(std::ostream& out, const MshPlan& p) {
  out << "$Nodes\n" << p.mesh.nodes.size() << '\n';
  for (std::size_t i = 0; i < p.mesh.nodes.size(); ++i) {
    const Vec3& x = p.mesh.nodes[i];
    out << p.node_tag[i] << ' ' << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
  }
  out << "$EndNodes\n";
}

// The physical tags an element is written with, one line each: its own
// (read from 2.2), or its entity's (4.1: Gmsh writes an element once for
// each physical group of its entity), or none (0).
std::vector<int> physicals_of(const MshPlan& p, const FileSlot& s) {
  if (!p.g.element_physicals.empty())
    return {s.other ? p.other(s.index).physical : p.g.element_physicals[s.index]};
  const std::vector<int>& groups = p.entities[slot_entity(p, s)].physical_tags;
  return groups.empty() ? std::vector<int>{0} : groups;
}

void write_elements_22(std::ostream& out, MshPlan& p) {
  std::ostringstream lines;
  use_round_trip_precision(lines);
  std::size_t count = 0;
  for (const FileSlot& s : p.order) {
    const GmshEntity& entity = p.entities[slot_entity(p, s)];
    const int type = slot_type(p, s);
    bool first = true;
    for (int physical : physicals_of(p, s)) {
      const long long own = s.other ? p.other(s.index).tag : p.element_tag[s.index];
      lines << (first ? own : p.next_element_tag++) << ' ' << type << " 2 " << physical << ' '
            << entity.tag;
      if (s.other) {
        for (int n : p.other(s.index).nodes) lines << ' ' << p.node_tag[n];
      } else {
        for (int k = 0; k < p.mesh.arity; ++k) lines << ' ' << p.node_tag[p.mesh.cell(s.index)[k]];
      }
      lines << '\n';
      first = false;
      ++count;
    }
  }
  out << "$Elements\n" << count << '\n' << lines.str() << "$EndElements\n";
}

}  // namespace

std::string write_msh(const OutputMesh& mesh, const MeshExtras& extras) {
  MshPlan p(mesh, extras);
  resolve_entities(p);
  resolve_tags(p);
  const bool v41 = p.g.version == MshVersion::V41;
  const bool sections = p.g.sections_version == p.g.version;
  std::ostringstream out;
  use_round_trip_precision(out);
  out << "$MeshFormat\n" << (v41 ? "4.1" : "2.2") << " 0 8\n$EndMeshFormat\n";
  write_physical_names(out, p.g);
  if (v41) {
    positive_entity_tags(p);
    recompute_boxes(p);
    write_entities_41(out, p);
  }
  if (sections) write_sections(out, p.g.head_sections);
  if (v41) {
    write_nodes_41(out, p);
    write_elements_41(out, p);
  } else {
    write_nodes_22(out, p);
    write_elements_22(out, p);
  }
  if (sections) write_sections(out, p.g.tail_sections);
  return out.str();
}

}  // namespace ralign::io::detail
