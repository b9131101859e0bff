// The faces of a tetrahedral mesh: the local face convention every 3-D piece
// shares, and the faces of all tetrahedra grouped by their vertex sets.
#pragma once

#include <array>
#include <vector>

#include "ralign/tet_mesh.hpp"

namespace ralign {

// Face k of tetrahedron (v0, v1, v2, v3) is the one opposite v_k, its
// vertices ordered so that the right-hand normal points out of the
// tetrahedron when the tetrahedron is positively oriented.
inline constexpr int kTetFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};

// The six edges of a tetrahedron as local vertex pairs.
inline constexpr int kTetEdge[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

using FaceKey = std::array<int, 3>;  // a face's vertices, ascending

// Face k of tet as it is oriented there (kTetFace).
FaceKey oriented_face(const Tet& tet, int k);
FaceKey sorted_face(const Tet& tet, int k);

// True when b lists the vertices of a in the same cyclic order (b is a
// rotation of a); false when it is a rotation of a reversed.
bool same_cyclic_order(const FaceKey& a, const FaceKey& b);

// Every face of every tetrahedron once per tetrahedron, as (sorted vertices,
// 4 t + k), in ascending order: faces with the same vertices are adjacent,
// by tetrahedron index. tets[t] must have indices in range.
struct FaceUse {
  FaceKey key;
  int code;  // 4 t + k
  bool operator<(const FaceUse& o) const { return key != o.key ? key < o.key : code < o.code; }
};
std::vector<FaceUse> sorted_face_uses(const std::vector<Tet>& tets);

// For each tetrahedron face (t, k), the code 4 g + k' of the face of the
// other tetrahedron on it, or -1 on the boundary. A face with three or more
// tetrahedra (non-manifold) is given no neighbour.
std::vector<std::array<int, 4>> face_neighbours(const std::vector<Tet>& tets);

}  // namespace ralign
