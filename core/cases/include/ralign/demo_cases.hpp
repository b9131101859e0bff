// Inputs of the paper's first application (section 5), made in memory so
// that the demo and the tests need no data files:
//   triangulated_grid  nx by ny squares over [x0,x1] x [y0,y1], each split
//                      along its lower-left to upper-right diagonal;
//                      nodes row by row from the lower left.
//   naca0012_curve     the NACA0012 profile, chord 1, leading edge at the
//                      origin, 36 cosine-spaced points (0 = trailing edge,
//                      18 = leading edge), rotated nose-up about the
//                      quarter chord by the angle of attack.
#pragma once

#include "ralign/curve_spec.hpp"
#include "ralign/mesh.hpp"

namespace ralign {

Mesh triangulated_grid(int nx, int ny, double x0, double x1, double y0, double y1);

// The annulus r0 <= |x - centre| <= r1: nr rings of quads by ns sectors,
// each quad split along a diagonal (alternating, so no direction is
// favoured). Both boundaries are curved walls, polygons of ns sides.
Mesh annulus_mesh(const Vec2& centre, double r0, double r1, int nr, int ns);

// A channel [0, 2] x [0, 1] graded towards its lower wall, as a solver's
// boundary-layer mesh: nx uniform columns, ny rows whose heights grow by
// `ratio` from the wall (the first rows are flat, the top ones near
// square), each cell split along its lower-left to upper-right diagonal.
Mesh graded_channel(int nx = 60, int ny = 30, double ratio = 1.12);

// The grid of shared/bench/README.md: 82 x 51 squares of side 0.025 over
// [-0.5, 1.55] x [-0.6375, 0.6375] (4,316 nodes, 8,364 triangles).
Mesh naca0012_grid();

// sharp: trailing edge a corner, leading edge prescribed (the bench's
// naca0012_aoaN.json). Otherwise the paper's set-up: one periodic spline
// with both edges prescribed (naca0012_smooth_aoaN.json).
CurveSpec naca0012_curve(double angle_of_attack_degrees, bool sharp);

// The Turek-Hron FSI benchmark (2006): a channel 2.5 x 0.41 with a cylinder
// of radius 0.05 at (0.2, 0.2) (a hole in the mesh, examples/turek_hron)
// and an elastic flag 0.35 x 0.02 on its downstream side. The flag's
// outline with the tip deflected by d: its centreline bent like a
// cantilever under a tip load, w(s) = d s^2 (3 - s) / 2 for s from root to
// tip, the outline +-0.01 off it; one open curve from the root's lower
// corner round the tip (two corners) back to the root's upper corner, both
// ends on the cylinder (the true circle).
CurveSpec turek_hron_flag(double tip_deflection, int points_per_side = 16);
// The tip deflection of step k of an FSI2-like swing: amplitude * sin(2 pi k / period).
double turek_hron_deflection(int step, double amplitude = 0.08, int period = 40);

// Surface demos (section 4.4 and the paper's orographic application).
// A terrain: the height field z = terrain_height(x, y) with two hills over
// [0, 1]^2, n by n squares (n = 59: 6,962 triangles).
double terrain_height(double x, double y);
Mesh terrain_mesh(int n = 59);
// Contour-like curves in the plane z = 0: a closed curve around the first
// hill, an open one across the valley, a closed one with three corners.
std::vector<CurveSpec> terrain_curves();
// The unit sphere (an icosahedron subdivided `levels` times).
Mesh sphere_mesh(int levels = 4);
// A closed curve in the plane z = 0 of radius r, lifted onto the upper half.
CurveSpec sphere_cap_curve(double r = 0.5, int points = 24);

}  // namespace ralign
