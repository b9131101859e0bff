#include "ralign/tet_demo_cases.hpp"

#include <cmath>
#include <cstdint>
#include <utility>

#include "ralign/demo_cases.hpp"

namespace ralign {
namespace {

// A reproducible value in [-1, 1] for node i and axis a (a hash, not a
// random generator, so every platform builds the same mesh).
double wobble(int i, int a) {
  std::uint32_t h =
      static_cast<std::uint32_t>(i) * 2654435761u + static_cast<std::uint32_t>(a) * 40503u;
  h ^= h >> 15;
  h *= 2246822519u;
  h ^= h >> 13;
  return (h & 0xffffff) / double(0xffffff) * 2.0 - 1.0;
}

double signed_volume(const TetMesh& m, const Tet& t) {
  const Vec3 a = m.nodes[t[1]] - m.nodes[t[0]], b = m.nodes[t[2]] - m.nodes[t[0]],
             c = m.nodes[t[3]] - m.nodes[t[0]];
  return a.dot(b.cross(c));
}

}  // namespace

TetMesh cube_tet_mesh(int n, double jitter) {
  TetMesh m;
  const auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  const double h = 1.0 / n;
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        Vec3 x(i * h, j * h, k * h);
        const bool interior = i > 0 && i < n && j > 0 && j < n && k > 0 && k < n;
        if (interior)
          for (int a = 0; a < 3; ++a) x[a] += jitter * h * wobble(id(i, j, k), a);
        m.nodes.push_back(x);
      }
  // Each cell's six tetrahedra share its diagonal from corner 0 to corner 7,
  // one for each order in which the three axes are stepped along.
  constexpr int kOrders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& order : kOrders) {
          int c[3] = {i, j, k};
          Tet t;
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[order[s]];
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          if (signed_volume(m, t) < 0) std::swap(t[2], t[3]);
          m.tets.push_back(t);
        }
  return m;
}

SurfaceSpec sphere_surface(const std::string& id, const Vec3& centre, double r, int levels) {
  SurfaceSpec s;
  s.id = id;
  s.triangulation = sphere_mesh(levels);
  for (Vec3& x : s.triangulation.nodes) x = centre + r * x;
  return s;
}

SurfaceSpec torus_surface(const std::string& id, const Vec3& centre, double R, double r, int nu,
                          int nv) {
  SurfaceSpec s;
  s.id = id;
  Mesh& m = s.triangulation;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      m.nodes.push_back(centre + Vec3((R + r * std::cos(v)) * std::cos(u),
                                      (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)));
    }
  const auto id_of = [nu, nv](int i, int j) { return (i % nu) * nv + (j % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const int a = id_of(i, j), b = id_of(i + 1, j), c = id_of(i + 1, j + 1), d = id_of(i, j + 1);
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  return s;
}

}  // namespace ralign
