#include "surface_fixtures.hpp"

#include <array>
#include <cmath>
#include <map>

namespace ralign::test {

Mesh icosphere(int level, double r) {
  const double p = (1 + std::sqrt(5.0)) / 2;
  Mesh m;
  m.nodes = {{-1, p, 0},  {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
             {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      m.nodes.push_back(0.5 * (m.nodes[a] + m.nodes[b]));
      return mid[key] = m.num_nodes() - 1;
    };
    std::vector<Triangle> next;
    for (const Triangle& t : m.triangles) {
      const int a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
      next.push_back({t[0], a, c});
      next.push_back({t[1], b, a});
      next.push_back({t[2], c, b});
      next.push_back({a, b, c});
    }
    m.triangles = next;
  }
  for (Vec3& v : m.nodes) v = r * v.normalized();
  return m;
}

Mesh cube_surface(int n, double size) {
  Mesh m;
  std::map<std::array<int, 3>, int> index;
  auto node = [&](std::array<int, 3> c) {
    auto it = index.find(c);
    if (it != index.end()) return it->second;
    m.nodes.emplace_back(size * c[0] / n, size * c[1] / n, size * c[2] / n);
    return index[c] = m.num_nodes() - 1;
  };
  // Side (axis, side): the grid in the other two axes (a, b), ordered so
  // that a x b points out of the cube.
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      int a = (axis + 1) % 3, b = (axis + 2) % 3;
      if (side == 0) std::swap(a, b);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          auto at = [&](int di, int dj) {
            std::array<int, 3> c{};
            c[axis] = side * n;
            c[a] = i + di;
            c[b] = j + dj;
            return node(c);
          };
          m.triangles.push_back({at(0, 0), at(1, 0), at(1, 1)});
          m.triangles.push_back({at(0, 0), at(1, 1), at(0, 1)});
        }
      }
    }
  }
  return m;
}

Mesh height_sheet(int n, double amplitude) {
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = double(i) / n, y = double(j) / n;
      m.nodes.emplace_back(x, y, amplitude * std::sin(3 * x) * std::cos(2 * y));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = i + (n + 1) * j;
      m.triangles.push_back({a, a + 1, a + n + 2});
      m.triangles.push_back({a, a + n + 2, a + n + 1});
    }
  return m;
}

Mesh lens_surface(int rings, int segments, double rho) {
  Mesh m;
  const double drop = std::sqrt(rho * rho - 1);
  auto ring_start = [&](int side, int k) {  // k = 0 the equator, shared
    return k == 0 ? 0 : segments * (1 + (side > 0 ? 0 : rings - 1) + (k - 1));
  };
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * M_PI * i / segments;
    m.nodes.emplace_back(std::cos(a), std::sin(a), 0.0);
  }
  for (int side : {1, -1})
    for (int k = 1; k < rings; ++k) {
      const double r = std::cos(0.5 * M_PI * k / rings);
      for (int i = 0; i < segments; ++i) {
        const double a = 2 * M_PI * (i + 0.5 * k) / segments;
        m.nodes.emplace_back(r * std::cos(a), r * std::sin(a),
                             side * (std::sqrt(rho * rho - r * r) - drop));
      }
    }
  const int north = m.num_nodes();
  m.nodes.emplace_back(0, 0, rho - drop);
  m.nodes.emplace_back(0, 0, -(rho - drop));
  for (int side : {1, -1}) {
    for (int k = 0; k + 1 < rings; ++k) {
      const int a0 = ring_start(side, k), b0 = ring_start(side, k + 1);
      for (int i = 0; i < segments; ++i) {
        const int a = a0 + i, a1 = a0 + (i + 1) % segments;
        const int b = b0 + i, b1 = b0 + (i + 1) % segments;
        m.triangles.push_back({a, a1, b});
        m.triangles.push_back({a1, b1, b});
      }
    }
    const int last = ring_start(side, rings - 1), pole = side > 0 ? north : north + 1;
    for (int i = 0; i < segments; ++i)
      m.triangles.push_back({last + i, last + (i + 1) % segments, pole});
  }
  return m;
}

SurfaceSpec spec_of(const std::string& id, const Mesh& m) {
  SurfaceSpec s;
  s.id = id;
  s.triangulation = m;
  return s;
}

double mean_edge(const Mesh& m) {
  double sum = 0;
  for (const Triangle& t : m.triangles)
    for (int k = 0; k < 3; ++k) sum += (m.nodes[t[(k + 1) % 3]] - m.nodes[t[k]]).norm();
  return sum / (3.0 * m.num_triangles());
}

}  // namespace ralign::test
