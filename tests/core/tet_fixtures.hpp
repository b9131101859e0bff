// Hand-built tetrahedral meshes for the 3-D unit tests.
#pragma once

#include "ralign/tet_mesh.hpp"

namespace ralign::test {

// The regular tetrahedron of unit edge, positively oriented.
TetMesh regular_tet();

// The unit cube as an n x n x n grid of cubes, each split into six
// tetrahedra around its main diagonal (Kuhn's subdivision: conforming,
// all positively oriented). Node (i, j, k) has index i + (n+1) (j + (n+1) k).
TetMesh cube_grid(int n);

}  // namespace ralign::test
