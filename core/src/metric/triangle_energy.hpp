// The mean-ratio objective of one triangle with all three vertices free:
// the term a triangle adds to the global objective (global_smoothing.hpp),
// Phi = sum_T f_T^n with f = |S|^2 / (2 det S), S = A W^-1 (eq. 3 summed
// over the whole mesh; the local objective of a node is the part of it
// that depends on that node). A = [p1 - p0, p2 - p0] is the triangle's
// edge matrix and W its target's: the equilateral triangle (the paper's
// ideal) or the triangle's own reference shape (target = reference).
//
// f depends on S only through its conformal and anti-conformal parts,
//   S = [z1 -z2; z2 z1] + [w1 w2; w2 -w1],  |S|^2 = 2(|z|^2 + |w|^2),
//   det S = |z|^2 - |w|^2,  f = (|z|^2 + |w|^2) / (|z|^2 - |w|^2)
// (f = 1 / mean ratio), so its Hessian in (z, w) has four eigenvectors in
// closed form: the two rotations of z and of w, and two in the plane of
// z/|z| and w/|w|. Clamping their eigenvalues at 0 gives the positive
// semi-definite Hessian of projected Newton without an eigensolver.
#pragma once

#include <Eigen/Dense>

#include "ralign/types.hpp"

namespace ralign {

// S = sum_v p_v c_v^T: the coefficients of the vertices in S's columns
// (c_0 = -(r_1 + r_2), c_1 = r_1, c_2 = r_2 with r_i the rows of W^-1).
struct TriangleTarget {
  Eigen::Matrix<double, 3, 2> c;
};

// W the equilateral triangle: shape only (f is scale invariant).
TriangleTarget ideal_target();
// W = [r1 - r0, r2 - r0], the triangle's reference shape. A degenerate or
// inverted reference triangle gets the ideal target.
TriangleTarget reference_target(const Vec2& r0, const Vec2& r1, const Vec2& r2);

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

// f^n at p (p0, p1, p2); +infinity when det S <= 0 (inverted or flat).
// With delta > 0, det S in f's denominator becomes h(det S) of eq. (2),
// finite everywhere, so that a tangled mesh can be untangled.
double triangle_energy(const TriangleTarget& t, const Vec2* p, int n, double delta = 0.0);
// f^n and its gradient in (x0, y0, x1, y1, x2, y2); +infinity and a zero
// gradient when det S <= 0 (and delta = 0).
double triangle_energy(const TriangleTarget& t, const Vec2* p, int n, Vec6& gradient,
                       double delta = 0.0);
// The same and the Hessian: with negative curvature clamped (PSD) when
// project, else the exact one.
double triangle_energy(const TriangleTarget& t, const Vec2* p, int n, Vec6& gradient, Mat6& hessian,
                       double delta = 0.0, bool project = true);

}  // namespace ralign
