// The cubic Bezier triangle of a surface patch and its PN construction
// (Vlachos, Peters, Boyd, Mitchell, "Curved PN triangles", I3D 2001).
//
// P(u, v) = sum_{i+j+k=3} b_ijk 3!/(i! j! k!) u^i v^j w^k, w = 1 - u - v:
// P(1, 0) = b300 is the triangle's vertex 0, P(0, 1) = b030 vertex 1,
// P(0, 0) = b003 vertex 2. Edge k is the border where the k-th of (u, v, w)
// vanishes, from vertex k+1 to vertex k+2 (mod 3); its four control points
// are the cubic Bezier curve of that border, which is all a neighbour
// sharing the edge needs to share it exactly.
#pragma once

#include <array>

#include "ralign/types.hpp"

namespace ralign {

using EdgeControls = std::array<Vec3, 4>;  // a border cubic, from its first vertex to its second

struct PatchDerivatives {
  Vec3 x, xu, xv;      // P and its first derivatives in u and v (w = 1 - u - v)
  Vec3 xuu, xuv, xvv;  // second derivatives
};

struct BezierTriangle {
  std::array<Vec3, 10> b;  // b[index(i, j)] = b_ij(3-i-j)

  static constexpr int index(int i, int j) { return i * 4 - i * (i - 1) / 2 + j; }
  Vec3 point(double u, double v) const;
  PatchDerivatives derivatives(double u, double v) const;
  // Unit normal (P_u x P_v, along the triangle's own orientation); the
  // control triangle's normal where P_u x P_v vanishes.
  Vec3 normal(double u, double v) const;
  EdgeControls edge(int k) const;
  // Control-point box (convex hull property), padded by point()'s rounding.
  Box3 bbox() const;
};

// The PN border cubic from p_i (unit normal n_i) to p_j (n_j): each inner
// control point is p_i + (p_j - p_i) / 3 projected into p_i's tangent plane.
EdgeControls pn_edge(const Vec3& pi, const Vec3& ni, const Vec3& pj, const Vec3& nj);

// The patch with the given borders (edges[k] from vertex k+1 to vertex
// k+2), its centre control point b111 = E + (E - V) / 2 as PN triangles
// have it (E the mean of the six inner border controls, V of the vertices).
BezierTriangle pn_triangle(const std::array<EdgeControls, 3>& edges);

}  // namespace ralign
