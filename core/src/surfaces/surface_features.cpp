#include "surfaces/surface_features.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace ralign {
namespace {

using Pair = std::array<int, 2>;  // an undirected edge, ascending

Pair pair_of(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

Vec3 face_normal(const Mesh& m, int f) {
  const Triangle& t = m.triangles[f];
  return (m.nodes[t[1]] - m.nodes[t[0]]).cross(m.nodes[t[2]] - m.nodes[t[0]]).normalized();
}

double angle_degrees(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.dot(b) / (a.norm() * b.norm()), -1.0, 1.0)) * 180.0 / M_PI;
}

// Feature face edges: dihedral angle above the feature angle, explicit, or border.
std::vector<std::array<char, 3>> mark_features(const Mesh& tri, const SurfaceEdges& edges,
                                               const SurfaceSpec& spec) {
  std::vector<Pair> explicit_edges;
  for (const auto& e : spec.feature_edges) explicit_edges.push_back(pair_of(e[0], e[1]));
  std::sort(explicit_edges.begin(), explicit_edges.end());
  std::vector<Vec3> normal(tri.num_triangles());
  for (int f = 0; f < tri.num_triangles(); ++f) normal[f] = face_normal(tri, f);
  std::vector<std::array<char, 3>> is(tri.num_triangles(), {0, 0, 0});
  for (int f = 0; f < tri.num_triangles(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int g = edges.neighbour[f][k];
      const Pair p = pair_of(edge_from(tri.triangles[f], k), edge_to(tri.triangles[f], k));
      is[f][k] = g < 0 || angle_degrees(normal[f], normal[g]) > spec.feature_angle ||
                 std::binary_search(explicit_edges.begin(), explicit_edges.end(), p);
    }
  }
  // Both sides of an edge agree (the dihedral test is symmetric up to rounding).
  for (int f = 0; f < tri.num_triangles(); ++f)
    for (int k = 0; k < 3; ++k)
      if (const int g = edges.neighbour[f][k]; g >= 0 && g < f)
        is[f][k] = is[g][edges.neighbour_edge[f][k]];
  return is;
}

// The feature graph: each vertex's feature neighbours, ascending.
std::vector<std::vector<int>> feature_graph(const Mesh& tri,
                                            const std::vector<std::array<char, 3>>& is) {
  std::vector<std::vector<int>> adj(tri.num_nodes());
  for (int f = 0; f < tri.num_triangles(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (!is[f][k]) continue;
      const int a = edge_from(tri.triangles[f], k), b = edge_to(tri.triangles[f], k);
      adj[a].push_back(b);
      adj[b].push_back(a);
    }
  }
  for (auto& a : adj) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  return adj;
}

// Chains of the feature graph: first the open ones from each end vertex
// (degree other than two) in ascending order, then the closed loops from
// their lowest vertex towards its lower neighbour.
struct Chain {
  std::vector<int> vertices;
  bool closed;
};

std::vector<Chain> chains(const std::vector<std::vector<int>>& adj) {
  std::set<Pair> used;
  auto is_used = [&](int a, int b) { return used.count(pair_of(a, b)) > 0; };
  std::vector<char> on_chain(adj.size(), 0);
  std::vector<Chain> out;
  auto walk = [&](int start, int next) {
    Chain c{{start}, false};
    int prev = start, cur = next;
    used.insert(pair_of(prev, cur));
    while (true) {
      c.vertices.push_back(cur);
      on_chain[cur] = 1;
      if (adj[cur].size() != 2 || cur == start) break;
      const int after = adj[cur][0] == prev ? adj[cur][1] : adj[cur][0];
      prev = cur, cur = after;
      used.insert(pair_of(prev, cur));
    }
    on_chain[start] = 1;
    if (cur == start && adj[start].size() == 2) {
      c.vertices.pop_back();  // a loop: the last vertex repeats the first
      c.closed = true;
    }
    out.push_back(std::move(c));
  };
  for (int v = 0; v < static_cast<int>(adj.size()); ++v) {
    if (adj[v].empty() || adj[v].size() == 2) continue;
    for (int w : adj[v])
      if (!is_used(v, w)) walk(v, w);
  }
  for (int v = 0; v < static_cast<int>(adj.size()); ++v)
    if (adj[v].size() == 2 && !on_chain[v]) walk(v, adj[v][0]);
  return out;
}

// Chain positions where the chain turns by more than the feature angle.
std::vector<int> sharp_turns(const Mesh& tri, const Chain& c, double feature_angle) {
  std::vector<int> turns;
  const int n = static_cast<int>(c.vertices.size());
  for (int i = c.closed ? 0 : 1; i < (c.closed ? n : n - 1); ++i) {
    const Vec3& p = tri.nodes[c.vertices[(i + n - 1) % n]];
    const Vec3& q = tri.nodes[c.vertices[i]];
    const Vec3& r = tri.nodes[c.vertices[(i + 1) % n]];
    if (angle_degrees(q - p, r - q) > feature_angle) turns.push_back(i);
  }
  return turns;
}

}  // namespace

SurfaceFeatures find_features(const Mesh& tri, const SurfaceEdges& edges, const SurfaceSpec& spec) {
  SurfaceFeatures out;
  out.is_feature = mark_features(tri, edges, spec);
  out.on_curve.assign(tri.num_triangles(), {});
  const std::vector<std::vector<int>> adj = feature_graph(tri, out.is_feature);
  for (int v = 0; v < tri.num_nodes(); ++v)
    if (!adj[v].empty() && adj[v].size() != 2) out.corners.push_back(v);
  // Segment of each feature edge, by its ascending vertex pair.
  std::vector<std::pair<Pair, EdgeOnCurve>> segment_of;
  for (const Chain& c : chains(adj)) {
    const int id = static_cast<int>(out.curves.size());
    const std::vector<int> turns = sharp_turns(tri, c, spec.feature_angle);
    for (int i : turns) out.corners.push_back(c.vertices[i]);
    std::vector<Vec3> points;
    for (int v : c.vertices) points.push_back(tri.nodes[v]);
    FeatureCurve fc{
        c.vertices, c.closed,
        build_space_curve(points, c.closed, turns,
                          "surface '" + spec.id + "', feature curve " + std::to_string(id))};
    const int n = static_cast<int>(c.vertices.size());
    for (int s = 0; s < fc.curve.num_segments(); ++s) {
      const int a = c.vertices[s], b = c.vertices[(s + 1) % n];
      segment_of.push_back({pair_of(a, b), {id, s, a > b}});  // reversed: relative to a < b
    }
    out.curves.push_back(std::move(fc));
  }
  std::sort(out.corners.begin(), out.corners.end());
  out.corners.erase(std::unique(out.corners.begin(), out.corners.end()), out.corners.end());
  std::sort(segment_of.begin(), segment_of.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  for (int f = 0; f < tri.num_triangles(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (!out.is_feature[f][k]) continue;
      const int a = edge_from(tri.triangles[f], k), b = edge_to(tri.triangles[f], k);
      const auto it =
          std::lower_bound(segment_of.begin(), segment_of.end(), pair_of(a, b),
                           [](const auto& x, const Pair& key) { return x.first < key; });
      EdgeOnCurve e = it->second;
      e.reversed = e.reversed != (a > b);  // against this face edge's direction a -> b
      out.on_curve[f][k] = e;
    }
  }
  return out;
}

}  // namespace ralign
