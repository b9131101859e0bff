// The 3-D demo's inputs (ralign demo --tets), built in memory: a
// tetrahedral mesh of the unit cube that conforms to nothing inside it, and
// closed surfaces given as coarse triangulations.
#pragma once

#include "ralign/surface_spec.hpp"
#include "ralign/tet_mesh.hpp"

namespace ralign {

// The unit cube in n^3 cells of six tetrahedra each (around each cell's
// main diagonal), every interior node moved by up to `jitter` cell sizes
// (a fixed pseudo-random pattern), so that the mesh is unstructured
// enough not to line up with a surface by chance. Positively oriented.
TetMesh cube_tet_mesh(int n, double jitter = 0.2);

// A sphere as an icosahedron refined `levels` times and pushed onto it.
SurfaceSpec sphere_surface(const std::string& id, const Vec3& centre, double r, int levels = 2);

// A torus about the axis through `centre` along z: tube radius r around a
// circle of radius R, nu by nv quadrilaterals split in two.
SurfaceSpec torus_surface(const std::string& id, const Vec3& centre, double R, double r,
                          int nu = 24, int nv = 12);

}  // namespace ralign
