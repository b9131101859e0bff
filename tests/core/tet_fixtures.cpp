#include "tet_fixtures.hpp"

#include <algorithm>
#include <array>
#include <cmath>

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

}  // namespace ralign::test
