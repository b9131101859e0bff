#include "mesh/tet_faces.hpp"

#include <algorithm>

namespace ralign {

FaceKey oriented_face(const Tet& tet, int k) {
  return {tet[kTetFace[k][0]], tet[kTetFace[k][1]], tet[kTetFace[k][2]]};
}

FaceKey sorted_face(const Tet& tet, int k) {
  FaceKey f = oriented_face(tet, k);
  std::sort(f.begin(), f.end());
  return f;
}

bool same_cyclic_order(const FaceKey& a, const FaceKey& b) {
  for (int r = 0; r < 3; ++r)
    if (b[0] == a[r] && b[1] == a[(r + 1) % 3] && b[2] == a[(r + 2) % 3]) return true;
  return false;
}

std::vector<FaceUse> sorted_face_uses(const std::vector<Tet>& tets) {
  std::vector<FaceUse> uses;
  uses.reserve(4 * tets.size());
  for (size_t t = 0; t < tets.size(); ++t)
    for (int k = 0; k < 4; ++k)
      uses.push_back({sorted_face(tets[t], k), static_cast<int>(4 * t) + k});
  std::sort(uses.begin(), uses.end());
  return uses;
}

std::vector<std::array<int, 4>> face_neighbours(const std::vector<Tet>& tets) {
  std::vector<std::array<int, 4>> across(tets.size(), {-1, -1, -1, -1});
  const std::vector<FaceUse> uses = sorted_face_uses(tets);
  for (size_t i = 0; i < uses.size();) {
    size_t j = i + 1;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    if (j - i == 2) {
      const int a = uses[i].code, b = uses[i + 1].code;
      across[a / 4][a % 4] = b;
      across[b / 4][b % 4] = a;
    }
    i = j;
  }
  return across;
}

}  // namespace ralign
