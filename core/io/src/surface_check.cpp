// check_surface and orient_surface (surface_io.hpp): a triangulation in
// 3-D, closed or open, checked through its edges and the fans around its
// vertices, and oriented across edges. Nothing is measured in a plane.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <queue>
#include <sstream>
#include <unordered_map>

#include "ralign/io/surface_io.hpp"
#include "surface_topology.hpp"

namespace ralign::io {

namespace {

void add(std::vector<MeshIssue>& out, MeshIssue::Kind kind, int index, const std::string& msg) {
  out.push_back({kind, index, msg});
}

std::string triple(const Triangle& t) {
  return std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " + std::to_string(t[2]);
}

bool check_vertices(const Mesh& s, int max_issues, std::vector<MeshIssue>& out) {
  for (int i = 0; i < s.num_nodes() && static_cast<int>(out.size()) < max_issues; ++i) {
    if (!s.nodes[i].allFinite()) {
      add(out, MeshIssue::Kind::NonFinite, i,
          "vertex " + std::to_string(i) + " has a coordinate that is not finite (NaN or infinite)");
    } else if (const double m = s.nodes[i].cwiseAbs().maxCoeff(); m > kMaxCoordinate) {
      add(out, MeshIssue::Kind::TooLarge, i,
          "vertex " + std::to_string(i) + " has " + coordinate_too_large(m));
    }
  }
  return out.empty();
}

bool check_triangle(const Mesh& s, int f, std::vector<MeshIssue>& out) {
  const Triangle& t = s.triangles[f];
  for (int v : t) {
    if (v < 0 || v >= s.num_nodes()) {
      add(out, MeshIssue::Kind::IndexOutOfRange, f,
          "triangle " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
              ", which does not exist (the surface has " + std::to_string(s.num_nodes()) +
              " vertices)");
      return false;
    }
  }
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
    add(out, MeshIssue::Kind::Degenerate, f,
        "triangle " + std::to_string(f) + " is degenerate: it repeats a vertex (" + triple(t) +
            ")");
    return false;
  }
  const Vec3 e1 = s.nodes[t[1]] - s.nodes[t[0]], e2 = s.nodes[t[2]] - s.nodes[t[0]];
  const Vec3 e3 = s.nodes[t[2]] - s.nodes[t[1]];
  const double longest = std::max({e1.squaredNorm(), e2.squaredNorm(), e3.squaredNorm()});
  if (e1.cross(e2).norm() <= 1e-14 * longest) {
    add(out, MeshIssue::Kind::Degenerate, f,
        "triangle " + std::to_string(f) + " is degenerate: its vertices " + triple(t) +
            " are collinear (zero area)");
    return false;
  }
  return true;
}

struct TriangleHash {
  std::size_t operator()(const Triangle& k) const {
    return (static_cast<std::size_t>(k[0]) * 73856093u) ^
           (static_cast<std::size_t>(k[1]) * 19349663u) ^
           (static_cast<std::size_t>(k[2]) * 83492791u);
  }
};

// Triangle by triangle: degenerate, repeated, edges in more than two.
void check_triangles(const Mesh& s, int max_issues, std::vector<MeshIssue>& out) {
  std::unordered_map<Triangle, int, TriangleHash> first;  // sorted vertices -> triangle
  std::unordered_map<std::uint64_t, int> uses;            // edge -> triangles
  for (int f = 0; f < s.num_triangles() && static_cast<int>(out.size()) < max_issues; ++f) {
    if (!check_triangle(s, f, out)) continue;
    Triangle k = s.triangles[f];
    std::sort(k.begin(), k.end());
    auto [it, inserted] = first.emplace(k, f);
    if (!inserted) {
      add(out, MeshIssue::Kind::Repeated, f,
          "triangle " + std::to_string(f) + " repeats triangle " + std::to_string(it->second) +
              " (vertices " + triple(k) + ")");
      continue;
    }
    const Triangle& t = s.triangles[f];
    for (int j = 0; j < 3; ++j) {
      if (++uses[detail::edge_key(t[j], t[(j + 1) % 3])] == 3) {
        add(out, MeshIssue::Kind::NonManifold, f,
            "triangle " + std::to_string(f) + ": edge (" + std::to_string(t[j]) + ", " +
                std::to_string(t[(j + 1) % 3]) +
                ") is shared by more than two triangles (non-manifold)");
      }
    }
  }
}

// A vertex whose triangles fall into several fans (joined only at the
// vertex, not through edges around it): two cones tip to tip.
void check_fans(const Mesh& s, const detail::SurfaceTopology& topo, std::vector<MeshIssue>& out) {
  // Union-find over corners (3 f + j); corners at one vertex whose
  // triangles share an edge through it are one fan.
  std::vector<int> parent(3 * s.triangles.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  };
  auto corner = [&](int f, int v) {
    const Triangle& t = s.triangles[f];
    return 3 * f + static_cast<int>(std::find(t.begin(), t.end(), v) - t.begin());
  };
  for (int f = 0; f < s.num_triangles(); ++f) {
    for (int j = 0; j < 3; ++j) {
      const int g = topo.neighbour[f][j];
      if (g < f) continue;
      const int a = s.triangles[f][j], b = s.triangles[f][(j + 1) % 3];
      for (int v : {a, b}) parent[find(corner(f, v))] = find(corner(g, v));
    }
  }
  std::vector<int> root_of_vertex(s.nodes.size(), -1);
  for (int f = 0; f < s.num_triangles(); ++f) {
    for (int j = 0; j < 3; ++j) {
      const int v = s.triangles[f][j], r = find(3 * f + j);
      if (root_of_vertex[v] < 0) root_of_vertex[v] = r;
      if (root_of_vertex[v] == r) continue;
      add(out, MeshIssue::Kind::NonManifold, f,
          "triangle " + std::to_string(f) + ": vertex " + std::to_string(v) +
              " joins fans of triangles that share no edge around it (non-manifold vertex)");
      return;
    }
  }
}

void check_orientable(const Mesh& s, const detail::SurfaceTopology& topo,
                      std::vector<MeshIssue>& out) {
  for (int f = 0; f < s.num_triangles(); ++f) {
    for (int j = 0; j < 3; ++j) {
      const int g = topo.neighbour[f][j];
      if (g <= f) continue;
      const int a = s.triangles[f][j], b = s.triangles[f][(j + 1) % 3];
      // Consistent neighbours traverse the edge in opposite directions once flipped.
      const bool same = detail::traverses(s.triangles[g], a, b);
      if (same == (topo.flip[f] == topo.flip[g])) {
        add(out, MeshIssue::Kind::NonOrientable, f,
            "triangles " + std::to_string(f) + " and " + std::to_string(g) +
                " cannot be oriented alike across their edge (" + std::to_string(a) + ", " +
                std::to_string(b) + "): the surface is not orientable (a Moebius strip)");
        return;
      }
    }
  }
}

}  // namespace

std::vector<MeshIssue> check_surface(const Mesh& surface, int max_issues) {
  std::vector<MeshIssue> out;
  if (surface.triangles.empty()) {
    add(out, MeshIssue::Kind::NoTriangles, 0, "the surface has no triangle");
    return out;
  }
  if (!check_vertices(surface, max_issues, out)) return out;
  check_triangles(surface, max_issues, out);
  if (!out.empty()) return out;
  const detail::SurfaceTopology topo = detail::surface_topology(surface);
  check_fans(surface, topo, out);
  if (out.empty()) check_orientable(surface, topo, out);
  return out;
}

int orient_surface(Mesh& surface) {
  const detail::SurfaceTopology topo = detail::surface_topology(surface);
  const std::size_t pieces = topo.closed.size();
  std::vector<double> volume(pieces, 0.0), magnitude(pieces, 0.0);
  std::vector<long long> flipped(pieces, 0), size(pieces, 0);
  for (int f = 0; f < surface.num_triangles(); ++f) {
    const Triangle& t = surface.triangles[f];
    const int c = topo.component[f];
    const double v = surface.nodes[t[0]].dot(surface.nodes[t[1]].cross(surface.nodes[t[2]]));
    volume[c] += topo.flip[f] ? -v : v;
    magnitude[c] += std::abs(v);
    flipped[c] += topo.flip[f];
    ++size[c];
  }
  std::vector<char> reverse(pieces);
  for (std::size_t c = 0; c < pieces; ++c) {
    // A volume of about zero (a closed surface through itself) has a sign
    // that depends on the order of the sum: orienting by it would not give
    // the same surface twice. Below a relative 1e-9 the majority decides.
    const bool by_volume = topo.closed[c] && std::abs(volume[c]) > 1e-9 * magnitude[c];
    // Reversing the piece's flips keeps the triangles given the other way.
    reverse[c] = by_volume ? volume[c] < 0.0 : 2 * flipped[c] > size[c];
  }
  int count = 0;
  for (int f = 0; f < surface.num_triangles(); ++f) {
    if (topo.flip[f] != reverse[topo.component[f]]) {
      std::swap(surface.triangles[f][1], surface.triangles[f][2]);
      ++count;
    }
  }
  return count;
}

}  // namespace ralign::io
