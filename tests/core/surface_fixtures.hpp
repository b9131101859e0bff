// Hand-built surface triangulations for the smooth-surface tests.
#pragma once

#include "ralign/surface_spec.hpp"

namespace ralign::test {

// The icosahedron of circumradius r subdivided `level` times (each triangle
// into four), vertices pushed onto the sphere: closed, outward.
Mesh icosphere(int level, double r);

// The surface of the cube [0, size]^3, each side an n x n grid of squares
// split into two triangles: closed, outward, 12 sharp edges, 8 corners.
Mesh cube_surface(int n, double size = 1.0);

// z = f(x, y) over an n x n grid of squares on [0, 1]^2: open, one border loop.
Mesh height_sheet(int n, double amplitude);

// A lens: two spherical caps of radius rho over the unit circle in z = 0,
// meeting there at a crease, as rings of `segments` points (k rings from the
// equator to each pole): closed, outward.
Mesh lens_surface(int rings, int segments, double rho);

// A spec named id around a triangulation, with the default feature angle.
SurfaceSpec spec_of(const std::string& id, const Mesh& m);

// Mean edge length of a triangulation.
double mean_edge(const Mesh& m);

}  // namespace ralign::test
