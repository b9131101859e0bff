// Checks and orientation of tetrahedral meshes, the sibling of mesh.cpp.
#include "ralign/tet_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <sstream>

#include "mesh/tet_faces.hpp"

namespace ralign {
namespace {

void add(std::vector<MeshIssue>& out, MeshIssue::Kind kind, int index, const std::string& msg) {
  out.push_back({kind, index, msg});
}

std::string list(const Tet& t) {
  std::ostringstream s;
  s << t[0] << ", " << t[1] << ", " << t[2] << ", " << t[3];
  return s.str();
}

bool indices_in_range(const TetMesh& mesh, int t, std::vector<MeshIssue>& out) {
  for (int v : mesh.tets[t]) {
    if (v < 0 || v >= mesh.num_nodes()) {
      std::ostringstream s;
      s << "tetrahedron " << t << " refers to node " << v << ", which does not exist (the mesh has "
        << mesh.num_nodes() << " nodes)";
      add(out, MeshIssue::Kind::IndexOutOfRange, t, s.str());
      return false;
    }
  }
  return true;
}

double longest_edge(const TetMesh& mesh, const Tet& t) {
  double l2 = 0;
  for (const auto& e : kTetEdge)
    l2 = std::max(l2, (mesh.nodes[t[e[1]]] - mesh.nodes[t[e[0]]]).squaredNorm());
  return std::sqrt(l2);
}

// Repeated vertices and zero volume: |V| <= 1e-14 (longest edge)^3, a
// relative test, so that the same shape is refused at every scale.
bool is_proper(const TetMesh& mesh, int t, std::vector<MeshIssue>& out) {
  const Tet& tet = mesh.tets[t];
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      if (tet[i] != tet[j]) continue;
      add(out, MeshIssue::Kind::Degenerate, t,
          "tetrahedron " + std::to_string(t) + " is degenerate: it repeats a node (" + list(tet) +
              ")");
      return false;
    }
  }
  const double l = longest_edge(mesh, tet), v = signed_volume(mesh, t);
  if (std::abs(v) <= 1e-14 * l * l * l) {
    std::ostringstream s;
    s << "tetrahedron " << t << " is degenerate: its nodes " << list(tet)
      << " are coplanar (volume " << v << ", longest edge " << l << ")";
    add(out, MeshIssue::Kind::Degenerate, t, s.str());
    return false;
  }
  return true;
}

void check_nodes(const TetMesh& mesh, int max_issues, std::vector<MeshIssue>& out) {
  for (int i = 0; i < mesh.num_nodes() && static_cast<int>(out.size()) < max_issues; ++i) {
    if (!mesh.nodes[i].allFinite()) {
      add(out, MeshIssue::Kind::NonFinite, i,
          "node " + std::to_string(i) + " has a coordinate that is not finite (NaN or infinite)");
    } else if (const double m = mesh.nodes[i].cwiseAbs().maxCoeff(); m > kMaxCoordinate) {
      add(out, MeshIssue::Kind::TooLarge, i,
          "node " + std::to_string(i) + " has " + coordinate_too_large(m));
    }
  }
}

// Tetrahedra with the same four nodes, each reported at its later index.
void check_repeated(const TetMesh& mesh, const std::vector<int>& proper, int max_issues,
                    std::vector<MeshIssue>& out) {
  std::vector<std::pair<Tet, int>> keys;
  keys.reserve(proper.size());
  for (int t : proper) {
    Tet k = mesh.tets[t];
    std::sort(k.begin(), k.end());
    keys.emplace_back(k, t);
  }
  std::sort(keys.begin(), keys.end());
  for (size_t i = 1; i < keys.size() && static_cast<int>(out.size()) < max_issues; ++i) {
    if (keys[i].first != keys[i - 1].first) continue;
    add(out, MeshIssue::Kind::Repeated, keys[i].second,
        "tetrahedron " + std::to_string(keys[i].second) + " repeats tetrahedron " +
            std::to_string(keys[i - 1].second) + " (nodes " + list(keys[i].first) + ")");
  }
}

// A face of three or more tetrahedra, reported at the third.
void check_manifold(const TetMesh& mesh, int max_issues, std::vector<MeshIssue>& out) {
  const std::vector<FaceUse> uses = sorted_face_uses(mesh.tets);
  for (size_t i = 2; i < uses.size() && static_cast<int>(out.size()) < max_issues; ++i) {
    if (uses[i].key != uses[i - 2].key) continue;
    if (i >= 3 && uses[i].key == uses[i - 3].key) continue;  // reported at the third use
    const FaceKey& f = uses[i].key;
    const int t = uses[i].code / 4;
    std::ostringstream s;
    s << "tetrahedron " << t << ": face (" << f[0] << ", " << f[1] << ", " << f[2]
      << ") is shared by more than two tetrahedra (non-manifold)";
    add(out, MeshIssue::Kind::NonManifold, t, s.str());
  }
}

// Swaps (relative to the first tetrahedron of each connected component) that
// orient every component consistently, found breadth first across shared
// faces: two tetrahedra agree when they list their common face in opposite
// cyclic orders. Also each component's signed volume with those swaps.
struct Orientation {
  std::vector<std::array<int, 4>> across;
  std::vector<int> component;  // #T
  std::vector<char> flip;      // #T
  std::vector<double> volume;  // per component
};

// True when tetrahedron g must be flipped relative to t for the two to agree
// across t's face k (g's face kg).
bool must_differ(const TetMesh& mesh, int t, int k, int g, int kg) {
  return same_cyclic_order(oriented_face(mesh.tets[t], k), oriented_face(mesh.tets[g], kg));
}

Orientation propagate_orientation(const TetMesh& mesh) {
  Orientation o;
  o.across = face_neighbours(mesh.tets);
  o.component.assign(mesh.tets.size(), -1);
  o.flip.assign(mesh.tets.size(), 0);
  for (int seed = 0; seed < mesh.num_tets(); ++seed) {
    if (o.component[seed] >= 0) continue;
    const int c = static_cast<int>(o.volume.size());
    o.volume.push_back(0.0);
    std::queue<int> todo;
    todo.push(seed);
    o.component[seed] = c;
    while (!todo.empty()) {
      const int t = todo.front();
      todo.pop();
      o.volume[c] += o.flip[t] ? -signed_volume(mesh, t) : signed_volume(mesh, t);
      for (int k = 0; k < 4; ++k) {
        const int code = o.across[t][k];
        if (code < 0 || o.component[code / 4] >= 0) continue;
        const int g = code / 4;
        o.component[g] = c;
        o.flip[g] = o.flip[t] != must_differ(mesh, t, k, g, code % 4);
        todo.push(g);
      }
    }
  }
  return o;
}

// Two neighbours that disagree whatever the propagation chose: no swaps can
// orient the mesh.
void check_orientable(const TetMesh& mesh, std::vector<MeshIssue>& out) {
  const Orientation o = propagate_orientation(mesh);
  for (int t = 0; t < mesh.num_tets(); ++t) {
    for (int k = 0; k < 4; ++k) {
      const int code = o.across[t][k], g = code / 4;
      if (code < 0 || g <= t) continue;
      if ((o.flip[t] != o.flip[g]) == must_differ(mesh, t, k, g, code % 4)) continue;
      const FaceKey f = sorted_face(mesh.tets[t], k);
      std::ostringstream s;
      s << "tetrahedra " << t << " and " << g << " cannot be oriented alike across their face ("
        << f[0] << ", " << f[1] << ", " << f[2] << "): the mesh is not orientable";
      add(out, MeshIssue::Kind::NonOrientable, t, s.str());
      return;
    }
  }
}

}  // namespace

std::vector<MeshIssue> check_tet_mesh(const TetMesh& mesh, int max_issues) {
  std::vector<MeshIssue> out;
  if (mesh.tets.empty()) {
    add(out, MeshIssue::Kind::NoTriangles, 0, "the mesh has no tetrahedron");
    return out;
  }
  check_nodes(mesh, max_issues, out);
  if (!out.empty()) return out;
  std::vector<int> proper;
  for (int t = 0; t < mesh.num_tets() && static_cast<int>(out.size()) < max_issues; ++t) {
    if (indices_in_range(mesh, t, out) && is_proper(mesh, t, out)) proper.push_back(t);
  }
  if (!out.empty()) return out;
  check_repeated(mesh, proper, max_issues, out);
  if (!out.empty()) return out;
  check_manifold(mesh, max_issues, out);
  if (out.empty()) check_orientable(mesh, out);
  return out;
}

int orient_consistently(TetMesh& mesh) {
  const Orientation o = propagate_orientation(mesh);
  // A tangled component can have a total volume of about zero, whose sign
  // then depends on the order of the sum (found by fuzzing: such a mesh
  // written and read back was flipped whole). Below a relative 1e-9 the
  // component keeps the orientation most of its tetrahedra were given.
  const std::size_t pieces = o.volume.size();
  std::vector<double> magnitude(pieces, 0.0);
  std::vector<long long> against(pieces, 0), size(pieces, 0);
  for (int t = 0; t < mesh.num_tets(); ++t) {
    const int c = o.component[t];
    magnitude[c] += std::abs(signed_volume(mesh, t));
    against[c] += o.flip[t];
    ++size[c];
  }
  std::vector<char> reverse(pieces);
  for (std::size_t c = 0; c < pieces; ++c)
    reverse[c] =
        std::abs(o.volume[c]) > 1e-9 * magnitude[c] ? o.volume[c] < 0.0 : 2 * against[c] > size[c];
  int flipped = 0;
  for (int t = 0; t < mesh.num_tets(); ++t) {
    if (o.flip[t] == static_cast<bool>(reverse[o.component[t]])) continue;
    std::swap(mesh.tets[t][2], mesh.tets[t][3]);
    ++flipped;
  }
  return flipped;
}

double signed_volume(const TetMesh& mesh, int t) {
  const Tet& k = mesh.tets[t];
  const Vec3& a = mesh.nodes[k[0]];
  return (mesh.nodes[k[1]] - a).dot((mesh.nodes[k[2]] - a).cross(mesh.nodes[k[3]] - a)) / 6.0;
}

int count_inverted(const TetMesh& mesh) {
  int n = 0;
  for (int t = 0; t < mesh.num_tets(); ++t) n += signed_volume(mesh, t) <= 0.0;
  return n;
}

}  // namespace ralign
