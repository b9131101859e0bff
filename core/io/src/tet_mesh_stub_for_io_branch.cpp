// TEMPORARY (io3d branch only): the functions tet_mesh.hpp declares, which
// the core implements in another branch. The io readers and their tests
// need them now; this file is deleted when the branches merge. It does every
// check the header describes, in the header's order, with check_mesh's
// message style, so that the readers' refusals read the same after the merge.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <sstream>
#include <unordered_map>

#include "ralign/tet_mesh.hpp"

namespace ralign {
namespace {

using Face = std::array<int, 3>;

struct FaceHash {
  std::size_t operator()(const Face& f) const {
    return (static_cast<std::size_t>(f[0]) * 73856093u) ^
           (static_cast<std::size_t>(f[1]) * 19349663u) ^
           (static_cast<std::size_t>(f[2]) * 83492791u);
  }
};

struct TetHash {
  std::size_t operator()(const Tet& t) const {
    return FaceHash()({t[0], t[1], t[2]}) ^ (static_cast<std::size_t>(t[3]) * 2654435761u);
  }
};

void add(std::vector<MeshIssue>& out, MeshIssue::Kind kind, int index, const std::string& msg) {
  out.push_back({kind, index, msg});
}

std::string nodes_of(const Tet& t) {
  std::ostringstream s;
  s << t[0] << ", " << t[1] << ", " << t[2] << ", " << t[3];
  return s.str();
}

// The face opposite vertex k, with the orientation the tetrahedron induces
// on it: +1 or -1 relative to the face's sorted vertex order. Two
// consistently oriented tetrahedra induce opposite orientations on a face
// they share (the boundary of a 3-chain cancels inside).
struct OrientedFace {
  Face sorted;
  int sign;
};

OrientedFace face_opposite(const Tet& t, int k) {
  Face f;
  for (int i = 0, j = 0; i < 4; ++i)
    if (i != k) f[j++] = t[i];
  // Removing vertex k of (0 1 2 3) leaves the face with sign (-1)^k.
  int sign = k % 2 == 0 ? 1 : -1;
  // Sorting three values: each swap flips the permutation's parity.
  if (f[0] > f[1]) std::swap(f[0], f[1]), sign = -sign;
  if (f[1] > f[2]) std::swap(f[1], f[2]), sign = -sign;
  if (f[0] > f[1]) std::swap(f[0], f[1]), sign = -sign;
  return {f, sign};
}

bool check_tet(const TetMesh& mesh, int t, std::vector<MeshIssue>& out) {
  const Tet& q = mesh.tets[t];
  for (int k = 0; k < 4; ++k) {
    if (q[k] < 0 || q[k] >= mesh.num_nodes()) {
      std::ostringstream s;
      s << "tetrahedron " << t << " refers to node " << q[k]
        << ", which does not exist (the mesh has " << mesh.num_nodes() << " nodes)";
      add(out, MeshIssue::Kind::IndexOutOfRange, t, s.str());
      return false;
    }
  }
  Tet sorted = q;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
    add(out, MeshIssue::Kind::Degenerate, t,
        "tetrahedron " + std::to_string(t) + " is degenerate: it repeats a node (" + nodes_of(q) +
            ")");
    return false;
  }
  const Vec3 e1 = mesh.nodes[q[1]] - mesh.nodes[q[0]];
  const Vec3 e2 = mesh.nodes[q[2]] - mesh.nodes[q[0]];
  const Vec3 e3 = mesh.nodes[q[3]] - mesh.nodes[q[0]];
  // Relative to the longest edge from node 0 cubed, as check_mesh compares
  // a triangle's area with its longest edge squared.
  const double scale = std::max({e1.norm(), e2.norm(), e3.norm()});
  if (std::abs(e1.dot(e2.cross(e3))) <= 1e-14 * scale * scale * scale) {
    add(out, MeshIssue::Kind::Degenerate, t,
        "tetrahedron " + std::to_string(t) + " is degenerate: its nodes " + nodes_of(q) +
            " are coplanar");
    return false;
  }
  return true;
}

bool check_nodes(const TetMesh& mesh, int max_issues, std::vector<MeshIssue>& out) {
  for (int i = 0; i < mesh.num_nodes() && static_cast<int>(out.size()) < max_issues; ++i) {
    if (!mesh.nodes[i].allFinite()) {
      add(out, MeshIssue::Kind::NonFinite, i,
          "node " + std::to_string(i) + " has a coordinate that is not finite (NaN or infinite)");
    } else if (const double m = mesh.nodes[i].cwiseAbs().maxCoeff(); m > kMaxCoordinate) {
      add(out, MeshIssue::Kind::TooLarge, i,
          "node " + std::to_string(i) + " has " + coordinate_too_large(m));
    }
  }
  return out.empty();
}

// Tetrahedra adjacent across each face (-1 on the boundary), for the
// breadth-first orientation; faces used more than twice were refused before.
std::vector<std::array<int, 4>> tet_neighbours(const TetMesh& mesh) {
  std::unordered_map<Face, std::array<int, 2>, FaceHash> owners;
  owners.reserve(mesh.tets.size() * 2);
  for (int t = 0; t < mesh.num_tets(); ++t) {
    for (int k = 0; k < 4; ++k) {
      auto [it, inserted] =
          owners.emplace(face_opposite(mesh.tets[t], k).sorted, std::array<int, 2>{t, -1});
      if (!inserted) it->second[1] = t;
    }
  }
  std::vector<std::array<int, 4>> nb(mesh.tets.size(), {-1, -1, -1, -1});
  for (int t = 0; t < mesh.num_tets(); ++t) {
    for (int k = 0; k < 4; ++k) {
      const auto& o = owners[face_opposite(mesh.tets[t], k).sorted];
      nb[t][k] = o[0] == t ? o[1] : o[0];
    }
  }
  return nb;
}

// The sign tetrahedron g induces on the face (sorted) it shares with another.
int sign_on(const Tet& g, const Face& sorted) {
  for (int k = 0; k < 4; ++k) {
    const OrientedFace f = face_opposite(g, k);
    if (f.sorted == sorted) return f.sign;
  }
  return 0;  // not reached for neighbours
}

// Flips relative to each component's first tetrahedron, found breadth first
// across shared faces, and each component's signed volume with those flips.
struct Orientation {
  std::vector<int> component;
  std::vector<char> flip;
  std::vector<double> volume;
};

Orientation propagate(const TetMesh& mesh, const std::vector<std::array<int, 4>>& nb) {
  Orientation o;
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
        const int g = nb[t][k];
        if (g < 0 || o.component[g] >= 0) continue;
        const OrientedFace f = face_opposite(mesh.tets[t], k);
        const int mine = o.flip[t] ? -f.sign : f.sign;
        o.component[g] = c;
        // A consistent neighbour induces the opposite sign on the face.
        o.flip[g] = sign_on(mesh.tets[g], f.sorted) == mine;
        todo.push(g);
      }
    }
  }
  return o;
}

void check_orientable(const TetMesh& mesh, std::vector<MeshIssue>& out) {
  const auto nb = tet_neighbours(mesh);
  const Orientation o = propagate(mesh, nb);
  for (int t = 0; t < mesh.num_tets(); ++t) {
    for (int k = 0; k < 4; ++k) {
      const int g = nb[t][k];
      if (g <= t) continue;
      const OrientedFace f = face_opposite(mesh.tets[t], k);
      const int mine = o.flip[t] ? -f.sign : f.sign;
      const int theirs =
          o.flip[g] ? -sign_on(mesh.tets[g], f.sorted) : sign_on(mesh.tets[g], f.sorted);
      if (mine != theirs) continue;
      std::ostringstream s;
      s << "tetrahedra " << t << " and " << g << " cannot be oriented alike across their face ("
        << f.sorted[0] << ", " << f.sorted[1] << ", " << f.sorted[2]
        << "): the mesh is not orientable";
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
  if (!check_nodes(mesh, max_issues, out)) return out;
  std::unordered_map<Tet, int, TetHash> seen;
  seen.reserve(mesh.tets.size());
  std::unordered_map<Face, int, FaceHash> face_uses;
  face_uses.reserve(mesh.tets.size() * 2);
  for (int t = 0; t < mesh.num_tets() && static_cast<int>(out.size()) < max_issues; ++t) {
    if (!check_tet(mesh, t, out)) continue;
    Tet key = mesh.tets[t];
    std::sort(key.begin(), key.end());
    auto [it, inserted] = seen.emplace(key, t);
    if (!inserted) {
      add(out, MeshIssue::Kind::Repeated, t,
          "tetrahedron " + std::to_string(t) + " repeats tetrahedron " +
              std::to_string(it->second) + " (nodes " + nodes_of(key) + ")");
      continue;
    }
    for (int k = 0; k < 4; ++k) {
      const Face f = face_opposite(mesh.tets[t], k).sorted;
      if (++face_uses[f] == 3) {
        std::ostringstream s;
        s << "tetrahedron " << t << ": face (" << f[0] << ", " << f[1] << ", " << f[2]
          << ") is shared by more than two tetrahedra (non-manifold)";
        add(out, MeshIssue::Kind::NonManifold, t, s.str());
      }
    }
  }
  if (out.empty()) check_orientable(mesh, out);
  return out;
}

double signed_volume(const TetMesh& mesh, int t) {
  const Tet& q = mesh.tets[t];
  const Vec3& a = mesh.nodes[q[0]];
  return (mesh.nodes[q[1]] - a).dot((mesh.nodes[q[2]] - a).cross(mesh.nodes[q[3]] - a)) / 6.0;
}

int count_inverted(const TetMesh& mesh) {
  int n = 0;
  for (int t = 0; t < mesh.num_tets(); ++t) n += signed_volume(mesh, t) <= 0.0;
  return n;
}

int orient_consistently(TetMesh& mesh) {
  const Orientation o = propagate(mesh, tet_neighbours(mesh));
  // A tangled component can have a total volume of about zero, whose sign
  // then depends on the order of the sum: found by fuzzing, such a mesh
  // written and read back was flipped whole. Below a relative 1e-9 the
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
  for (std::size_t c = 0; c < pieces; ++c) {
    reverse[c] =
        std::abs(o.volume[c]) > 1e-9 * magnitude[c] ? o.volume[c] < 0.0 : 2 * against[c] > size[c];
  }
  int flipped = 0;
  for (int t = 0; t < mesh.num_tets(); ++t) {
    if (o.flip[t] != static_cast<bool>(reverse[o.component[t]])) {
      std::swap(mesh.tets[t][2], mesh.tets[t][3]);
      ++flipped;
    }
  }
  return flipped;
}

}  // namespace ralign
