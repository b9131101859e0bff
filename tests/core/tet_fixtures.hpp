// Hand-built tetrahedral meshes for the 3-D unit tests.
#pragma once

#include "metric/tet_objective.hpp"
#include "ralign/tet_mesh.hpp"

namespace ralign::test {

// The regular tetrahedron of unit edge, positively oriented.
TetMesh regular_tet();

// The unit cube as an n x n x n grid of cubes, each split into six
// tetrahedra around its main diagonal (Kuhn's subdivision: conforming,
// all positively oriented). Node (i, j, k) has index i + (n+1) (j + (n+1) k).
TetMesh cube_grid(int n);

// The star of a node at the origin whose link is a convex polyhedron around
// it: one tetrahedron per face, (origin, a, b, c) positively oriented.
// The regular octahedron (vertices +-e_i) and the regular icosahedron of
// circumradius 1; jitter > 0 moves the icosahedron's vertices off their
// places by about that much (deterministically), breaking the symmetry.
TetLocalMesh octahedron_star();
TetLocalMesh icosahedron_star(double jitter = 0.0);

}  // namespace ralign::test
