#include "mesh/boundary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ralign {
namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Closest point of the segment [a, b] to x, as the fraction along it.
double closest_fraction(const Vec2& a, const Vec2& b, const Vec2& x) {
  const Vec2 d = b - a;
  const double dd = d.squaredNorm();
  return dd > 0 ? std::clamp((x - a).dot(d) / dd, 0.0, 1.0) : 0.0;
}

}  // namespace

Boundary::Boundary(const Mesh& mesh, const Topology& topo, double corner_degrees) {
  const int nv = mesh.num_nodes();
  loop_.assign(nv, -1);
  index_.assign(nv, -1);
  arc_.assign(nv, 0.0);
  corner_.assign(nv, 0);
  // Outgoing boundary edges of each node; a node with more than one (two
  // parts of the mesh touching at a vertex) is a pinch and stays fixed.
  std::vector<std::vector<int>> out(nv);
  for (size_t e = 0; e < topo.boundary_edges.size(); ++e)
    out[topo.boundary_edges[e][0]].push_back(static_cast<int>(e));
  std::vector<char> used(topo.boundary_edges.size(), 0);
  for (size_t e0 = 0; e0 < topo.boundary_edges.size(); ++e0) {
    if (used[e0]) continue;
    Loop l;
    int e = static_cast<int>(e0);
    while (e >= 0 && !used[e]) {
      used[e] = 1;
      const int a = topo.boundary_edges[e][0], b = topo.boundary_edges[e][1];
      l.nodes.push_back(a);
      e = -1;
      for (int f : out[b])
        if (!used[f]) {
          e = f;
          break;
        }
    }
    const int id = static_cast<int>(loops_.size());
    const int m = static_cast<int>(l.nodes.size());
    l.arc.assign(m + 1, 0.0);
    for (int i = 0; i < m; ++i) {
      const int v = l.nodes[i];
      l.x.push_back(mesh.xy(v));
      if (loop_[v] < 0) {  // a pinch node is listed by its first loop
        loop_[v] = id;
        index_[v] = i;
      } else {
        corner_[v] = 1;
      }
      if (out[v].size() > 1) corner_[v] = 1;
    }
    for (int i = 0; i < m; ++i) l.arc[i + 1] = l.arc[i] + (l.x[(i + 1) % m] - l.x[i]).norm();
    l.length = l.arc[m];
    const double cos_limit = std::cos(corner_degrees * M_PI / 180.0);
    for (int i = 0; i < m; ++i) {
      const Vec2 in = (l.x[i] - l.x[(i + m - 1) % m]).normalized();
      const Vec2 on = (l.x[(i + 1) % m] - l.x[i]).normalized();
      if (in.dot(on) < cos_limit || m < 3) corner_[l.nodes[i]] = 1;
      arc_[l.nodes[i]] = l.arc[i];
    }
    loops_.push_back(std::move(l));
  }
  // A grid over the edges padded by their length, for the points near them.
  std::vector<Box2> boxes;
  std::vector<int> ids;
  for (int li = 0; li < num_loops(); ++li) {
    const Loop& l = loops_[li];
    const int m = static_cast<int>(l.nodes.size());
    for (int i = 0; i < m; ++i) {
      const Vec2 &a = l.x[i], &b = l.x[(i + 1) % m];
      const double pad = (b - a).norm();
      Box2 box;
      box.extend(a - Vec2(pad, pad));
      box.extend(b + Vec2(pad, pad));
      box.extend(a + Vec2(pad, pad));
      box.extend(b - Vec2(pad, pad));
      ids.push_back(static_cast<int>(edge_of_item_.size()));
      edge_of_item_.push_back({li, i});
      boxes.push_back(box);
    }
  }
  grid_ = BoxGrid(boxes, ids);
}

int Boundary::prev(int v) const {
  const Loop& l = loops_[loop_[v]];
  const int m = static_cast<int>(l.nodes.size());
  return l.nodes[(index_[v] + m - 1) % m];
}

int Boundary::next(int v) const {
  const Loop& l = loops_[loop_[v]];
  return l.nodes[(index_[v] + 1) % l.nodes.size()];
}

int Boundary::piece_at(const Loop& l, double s) const {
  const auto it = std::upper_bound(l.arc.begin(), l.arc.end() - 1, s);
  return std::clamp(static_cast<int>(it - l.arc.begin()) - 1, 0,
                    static_cast<int>(l.nodes.size()) - 1);
}

Vec2 Boundary::point(int loop, double s) const {
  const Loop& l = loops_[loop];
  s = std::fmod(s, l.length);
  if (s < 0) s += l.length;
  const int i = piece_at(l, s);
  const int m = static_cast<int>(l.nodes.size());
  const double len = l.arc[i + 1] - l.arc[i];
  const double f = len > 0 ? (s - l.arc[i]) / len : 0.0;
  return l.x[i] + f * (l.x[(i + 1) % m] - l.x[i]);
}

double Boundary::locate(int v, const Vec2& x) const {
  const Loop& l = loops_[loop_[v]];
  const int m = static_cast<int>(l.nodes.size());
  // Outwards from v's reference place: a node that moved along its loop is
  // on a piece near it, and exactly on it (up to rounding).
  double best_d = std::numeric_limits<double>::infinity(), best_s = arc_[v];
  for (int k = 0; k < m; ++k) {
    const int i = (index_[v] + (k % 2 ? -(k + 1) / 2 : k / 2) + m) % m;
    const Vec2 &a = l.x[i], &b = l.x[(i + 1) % m];
    const double f = closest_fraction(a, b, x);
    const double d = (a + f * (b - a) - x).norm();
    if (d < best_d) {
      best_d = d;
      best_s = l.arc[i] + f * (l.arc[i + 1] - l.arc[i]);
    }
    if (best_d <= 1e-12 * (b - a).norm()) break;
  }
  return best_s;
}

BoundaryPoint Boundary::nearest(const Vec2& x) const {
  BoundaryPoint p;
  p.distance = std::numeric_limits<double>::infinity();
  const auto [begin, end] = grid_.at(x);
  for (const int* it = begin; it != end; ++it) {
    const auto [li, i] = edge_of_item_[*it];
    const Loop& l = loops_[li];
    const Vec2 &a = l.x[i], &b = l.x[(i + 1) % l.nodes.size()];
    const double f = closest_fraction(a, b, x);
    const Vec2 q = a + f * (b - a);
    const double d = (q - x).norm();
    if (d < p.distance) p = {li, l.arc[i] + f * (l.arc[i + 1] - l.arc[i]), q, d, l.nodes[i]};
  }
  return p;
}

std::vector<BoundaryPiece> Boundary::pieces(int loop, double s0, double s1) const {
  const Loop& l = loops_[loop];
  const int m = static_cast<int>(l.nodes.size());
  std::vector<BoundaryPiece> out;
  double s = s0;
  while (s < s1) {
    const double wraps = std::floor(s / l.length) * l.length;
    const int i = piece_at(l, s - wraps);
    const double end = std::min(s1, l.arc[i + 1] + wraps);
    const Vec2 d = (l.x[(i + 1) % m] - l.x[i]).normalized();
    if (!out.empty() && std::abs(cross(out.back().direction, d)) <= 1e-12 &&
        out.back().direction.dot(d) > 0) {
      out.back().s1 = end;  // collinear with the last piece: one straight run
    } else {
      out.push_back({s, end, point(loop, s), d});
    }
    if (end <= s) break;  // a zero-length piece at the end of the loop
    s = end;
  }
  return out;
}

}  // namespace ralign
