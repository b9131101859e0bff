#include "tet_fixtures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace ralign::test {

TetMesh regular_tet() {
  TetMesh m;
  m.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, std::sqrt(3.0) / 2, 0),
             Vec3(0.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3.0))};
  m.tets = {{0, 1, 2, 3}};
  return m;
}

TetMesh cube_grid(int n) {
  TetMesh m;
  const int s = n + 1;
  auto id = [s](int i, int j, int k) { return i + s * (j + s * k); };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        m.nodes.emplace_back(double(i) / n, double(j) / n, double(k) / n);
  // Each permutation of the axes walks from the cube's lowest corner to its
  // highest one step an axis at a time; its sign is the tetrahedron's.
  std::array<int, 3> perm{0, 1, 2};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        perm = {0, 1, 2};
        do {
          std::array<int, 3> c{i, j, k};
          Tet t;
          t[0] = id(c[0], c[1], c[2]);
          for (int step = 0; step < 3; ++step) {
            ++c[perm[step]];
            t[step + 1] = id(c[0], c[1], c[2]);
          }
          const int inversions = (perm[0] > perm[1]) + (perm[0] > perm[2]) + (perm[1] > perm[2]);
          if (inversions % 2) std::swap(t[2], t[3]);
          m.tets.push_back(t);
        } while (std::next_permutation(perm.begin(), perm.end()));
      }
  return m;
}

namespace {

// One tetrahedron per face of a closed triangulated polyhedron around the
// origin, its vertices swapped where the face was listed inwards.
TetLocalMesh star_of(const std::vector<Vec3>& v, const std::vector<std::array<int, 3>>& faces) {
  TetLocalMesh m;
  for (const auto& f : faces) {
    if (v[f[0]].dot(v[f[1]].cross(v[f[2]])) > 0)
      m.add(v[f[0]], v[f[1]], v[f[2]]);
    else
      m.add(v[f[0]], v[f[2]], v[f[1]]);
  }
  return m;
}

}  // namespace

TetLocalMesh octahedron_star() {
  std::vector<Vec3> v{Vec3(1, 0, 0),  Vec3(-1, 0, 0), Vec3(0, 1, 0),
                      Vec3(0, -1, 0), Vec3(0, 0, 1),  Vec3(0, 0, -1)};
  std::vector<std::array<int, 3>> faces;
  for (int x : {0, 1})
    for (int y : {2, 3})
      for (int z : {4, 5}) faces.push_back({x, y, z});
  return star_of(v, faces);
}

TetLocalMesh icosahedron_star(double jitter) {
  const double p = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> v{{-1, p, 0},  {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
                      {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  for (size_t i = 0; i < v.size(); ++i) {
    v[i].normalize();
    v[i] += jitter * Vec3(std::sin(3.0 * i + 1), std::cos(5.0 * i), std::sin(7.0 * i + 2));
  }
  const std::vector<std::array<int, 3>> faces{
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  return star_of(v, faces);
}

}  // namespace ralign::test
