#include "ralign/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <sstream>
#include <unordered_map>

namespace ralign {
namespace {

using EdgeKey = std::uint64_t;

EdgeKey edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<EdgeKey>(a) << 32) | static_cast<std::uint32_t>(b);
}

std::string str(const std::ostringstream& s) { return s.str(); }

void add(std::vector<MeshIssue>& out, MeshIssue::Kind kind, int index, const std::string& msg) {
  out.push_back({kind, index, msg});
}

// Index range, repeated vertices and zero area, per triangle.
bool check_triangle(const Mesh& mesh, int f, std::vector<MeshIssue>& out) {
  const Triangle& t = mesh.triangles[f];
  for (int k = 0; k < 3; ++k) {
    if (t[k] < 0 || t[k] >= mesh.num_nodes()) {
      std::ostringstream s;
      s << "triangle " << f << " refers to node " << t[k] << ", which does not exist (the mesh has "
        << mesh.num_nodes() << " nodes)";
      add(out, MeshIssue::Kind::IndexOutOfRange, f, str(s));
      return false;
    }
  }
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
    std::ostringstream s;
    s << "triangle " << f << " is degenerate: it repeats a node (" << t[0] << ", " << t[1] << ", "
      << t[2] << ")";
    add(out, MeshIssue::Kind::Degenerate, f, str(s));
    return false;
  }
  const Vec3 e1 = mesh.nodes[t[1]] - mesh.nodes[t[0]];
  const Vec3 e2 = mesh.nodes[t[2]] - mesh.nodes[t[0]];
  const double scale = std::max(e1.squaredNorm(), e2.squaredNorm());
  if (e1.cross(e2).norm() <= 1e-14 * scale) {
    std::ostringstream s;
    s << "triangle " << f << " is degenerate: its nodes " << t[0] << ", " << t[1] << ", " << t[2]
      << " are collinear";
    add(out, MeshIssue::Kind::Degenerate, f, str(s));
    return false;
  }
  return true;
}

// Triangles adjacent across each edge, for orientation propagation.
std::vector<std::array<int, 3>> triangle_neighbours(const Mesh& mesh) {
  std::unordered_map<EdgeKey, std::array<int, 2>> owners;
  owners.reserve(mesh.triangles.size() * 2);
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Triangle& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] =
          owners.emplace(edge_key(t[k], t[(k + 1) % 3]), std::array<int, 2>{f, -1});
      if (!inserted) it->second[1] = f;
    }
  }
  std::vector<std::array<int, 3>> nb(mesh.triangles.size(), {-1, -1, -1});
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Triangle& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const auto& o = owners[edge_key(t[k], t[(k + 1) % 3])];
      nb[f][k] = o[0] == f ? o[1] : o[0];
    }
  }
  return nb;
}

// True when g traverses the edge (a, b) in the same direction as a triangle
// that holds it as a -> b: then one of the two must be flipped.
bool same_direction(const Triangle& g, int a, int b) {
  for (int k = 0; k < 3; ++k)
    if (g[k] == a && g[(k + 1) % 3] == b) return true;
  return false;
}

// Flips (relative to the first triangle of each connected component) that
// orient every component consistently, found breadth first across shared
// edges, and each component's signed xy area with those flips.
struct Orientation {
  std::vector<int> component;  // #F
  std::vector<char> flip;      // #F
  std::vector<double> area;    // per component, summed in visiting order
};

Orientation propagate_orientation(const Mesh& mesh, const std::vector<std::array<int, 3>>& nb) {
  Orientation o;
  o.component.assign(mesh.triangles.size(), -1);
  o.flip.assign(mesh.triangles.size(), 0);
  for (int seed = 0; seed < mesh.num_triangles(); ++seed) {
    if (o.component[seed] >= 0) continue;
    const int c = static_cast<int>(o.area.size());
    o.area.push_back(0.0);
    std::queue<int> todo;
    todo.push(seed);
    o.component[seed] = c;
    while (!todo.empty()) {
      const int f = todo.front();
      todo.pop();
      const Triangle& t = mesh.triangles[f];
      o.area[c] += o.flip[f] ? -signed_area(mesh, f) : signed_area(mesh, f);
      for (int k = 0; k < 3; ++k) {
        const int g = nb[f][k];
        if (g < 0 || o.component[g] >= 0) continue;
        // f traverses this edge as (a, b) once its own flip is applied; a
        // consistent neighbour must traverse it as (b, a).
        int a = t[k], b = t[(k + 1) % 3];
        if (o.flip[f]) std::swap(a, b);
        o.component[g] = c;
        o.flip[g] = same_direction(mesh.triangles[g], a, b);
        todo.push(g);
      }
    }
  }
  return o;
}

// A mesh no flips can orient consistently (a Moebius strip, or triangles
// joined into a twisted loop) has two neighbours that traverse their shared
// edge the same way whichever way the propagation turned them. Refused,
// because orienting such a mesh would depend on its triangle order: a mesh
// written and read back would be another mesh.
void check_orientable(const Mesh& mesh, std::vector<MeshIssue>& out) {
  const auto nb = triangle_neighbours(mesh);
  const Orientation o = propagate_orientation(mesh, nb);
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Triangle& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const int g = nb[f][k];
      if (g <= f) continue;
      int a = t[k], b = t[(k + 1) % 3];
      if (o.flip[f]) std::swap(a, b);
      if (same_direction(mesh.triangles[g], a, b) == static_cast<bool>(o.flip[g])) continue;
      std::ostringstream s;
      s << "triangles " << f << " and " << g << " cannot be oriented alike across their edge ("
        << t[k] << ", " << t[(k + 1) % 3] << "): the mesh is not orientable (a Moebius strip)";
      add(out, MeshIssue::Kind::NonOrientable, f, str(s));
      return;
    }
  }
}

}  // namespace

std::string coordinate_too_large(double magnitude) {
  std::ostringstream s;
  s << "a coordinate of magnitude " << magnitude << ", above " << kMaxCoordinate
    << ": lengths to the fourth power would overflow";
  return s.str();
}

std::vector<MeshIssue> check_mesh(const Mesh& mesh, int max_issues) {
  std::vector<MeshIssue> out;
  if (mesh.triangles.empty()) {
    add(out, MeshIssue::Kind::NoTriangles, 0, "the mesh has no triangle");
    return out;
  }
  for (int i = 0; i < mesh.num_nodes() && static_cast<int>(out.size()) < max_issues; ++i) {
    if (!mesh.nodes[i].allFinite()) {
      std::ostringstream s;
      s << "node " << i << " has a coordinate that is not finite (NaN or infinite)";
      add(out, MeshIssue::Kind::NonFinite, i, str(s));
    } else if (const double m = mesh.nodes[i].cwiseAbs().maxCoeff(); m > kMaxCoordinate) {
      add(out, MeshIssue::Kind::TooLarge, i,
          "node " + std::to_string(i) + " has " + coordinate_too_large(m));
    }
  }
  if (!out.empty()) return out;
  struct TriangleHash {
    size_t operator()(const std::array<int, 3>& k) const {
      return (static_cast<size_t>(k[0]) * 73856093u) ^ (static_cast<size_t>(k[1]) * 19349663u) ^
             (static_cast<size_t>(k[2]) * 83492791u);
    }
  };
  std::unordered_map<std::array<int, 3>, int, TriangleHash> seen;
  seen.reserve(mesh.triangles.size());
  std::unordered_map<EdgeKey, int> edge_uses;
  edge_uses.reserve(mesh.triangles.size() * 2);
  for (int f = 0; f < mesh.num_triangles() && static_cast<int>(out.size()) < max_issues; ++f) {
    if (!check_triangle(mesh, f, out)) continue;
    std::array<int, 3> key = mesh.triangles[f];
    std::sort(key.begin(), key.end());
    auto [it, inserted] = seen.emplace(key, f);
    if (!inserted) {
      std::ostringstream s;
      s << "triangle " << f << " repeats triangle " << it->second << " (nodes " << key[0] << ", "
        << key[1] << ", " << key[2] << ")";
      add(out, MeshIssue::Kind::Repeated, f, str(s));
      continue;
    }
    const Triangle& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      if (++edge_uses[edge_key(t[k], t[(k + 1) % 3])] == 3) {
        std::ostringstream s;
        s << "triangle " << f << ": edge (" << t[k] << ", " << t[(k + 1) % 3]
          << ") is shared by more than two triangles (non-manifold)";
        add(out, MeshIssue::Kind::NonManifold, f, str(s));
      }
    }
  }
  if (out.empty()) check_orientable(mesh, out);
  return out;
}

bool is_planar(const Mesh& mesh) {
  // Nodes in no triangle take no part in an alignment (check_mesh), so they
  // do not make a plane mesh a surface.
  return std::all_of(mesh.triangles.begin(), mesh.triangles.end(), [&](const Triangle& t) {
    return mesh.nodes[t[0]].z() == 0.0 && mesh.nodes[t[1]].z() == 0.0 &&
           mesh.nodes[t[2]].z() == 0.0;
  });
}

double signed_area(const Mesh& mesh, int f) {
  const Triangle& t = mesh.triangles[f];
  const Vec2 a = mesh.xy(t[0]), b = mesh.xy(t[1]), c = mesh.xy(t[2]);
  return 0.5 * ((b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x()));
}

int count_inverted(const Mesh& mesh) {
  int n = 0;
  for (int f = 0; f < mesh.num_triangles(); ++f) n += signed_area(mesh, f) <= 0.0;
  return n;
}

int orient_consistently(Mesh& mesh) {
  Orientation o = propagate_orientation(mesh, triangle_neighbours(mesh));
  const std::vector<int>& component = o.component;
  const std::vector<char>& flip = o.flip;
  std::vector<double>& area = o.area;
  // A closed surface projects to no net area: orient it by its volume instead.
  std::vector<double> abs_area(area.size(), 0.0), volume(area.size(), 0.0);
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const Triangle& t = mesh.triangles[f];
    const double v = mesh.nodes[t[0]].dot(mesh.nodes[t[1]].cross(mesh.nodes[t[2]]));
    abs_area[component[f]] += std::abs(signed_area(mesh, f));
    volume[component[f]] += flip[f] ? -v : v;
  }
  for (size_t c = 0; c < area.size(); ++c)
    if (std::abs(area[c]) <= 1e-9 * abs_area[c]) area[c] = volume[c];
  int flipped = 0;
  for (int f = 0; f < mesh.num_triangles(); ++f) {
    const bool reverse = flip[f] != (area[component[f]] < 0.0);
    if (reverse) {
      std::swap(mesh.triangles[f][1], mesh.triangles[f][2]);
      ++flipped;
    }
  }
  return flipped;
}

}  // namespace ralign
