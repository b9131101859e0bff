// The local objective of section 3: the mean-ratio objective of the local
// mesh N(q) around a free node, with the h(sigma) modification (eq. 2) that
// removes the barrier so that tangled local meshes can be untangled.
#pragma once

#include <vector>

#include "ralign/types.hpp"

namespace ralign {

// The local mesh N(q): for each triangle around the free node x, its other
// two vertices (a, b) with (x, a, b) counter-clockwise, and optionally a
// metric per triangle. On a surface N(q) is the local mesh M(p) seen in a
// plane; a linear map L takes that plane back onto the triangle's own
// plane, so that S = L A W^-1 is the weighted Jacobian of the triangle on
// the surface and its ideal is equilateral there, not in the plane
// (section 4.4). The objective needs only M = L^T L and det L. Without a
// metric, L = I.
//
// Optionally a target per triangle (AlignOptions::target = Reference): W
// is then the triangle's own reference shape instead of the equilateral
// one, so S = I at the reference and a graded mesh keeps its grading. With
// R = W^-1, |S|^2 = sum_ij (R R^T)_ij (e_i . M e_j) and det S = det L
// det[e1 e2] det R; the objective needs only R R^T = (W^T W)^-1 (the
// inverse Gram of the reference edges, any frame) and det R. Without a
// target, W is the unit equilateral triangle.
struct LocalMesh {
  std::vector<Vec2> a, b;
  std::vector<Mat2> gram;     // M = L^T L: empty, or one per triangle
  std::vector<double> det_l;  // det L, with gram
  std::vector<Mat2> target;   // R R^T: empty, or one per triangle
  std::vector<double> det_r;  // det R, with target
  int size() const { return static_cast<int>(a.size()); }
  void clear() {
    a.clear();
    b.clear();
    gram.clear();
    det_l.clear();
    target.clear();
    det_r.clear();
  }
  void add_metric(const Mat2& L) {
    gram.push_back(L.transpose() * L);
    det_l.push_back(L.determinant());
  }
  // The reference triangle's edges from the free node, e1 and e2 (in any
  // frame: only their lengths and dot product count); a flat or inverted
  // one gets the equilateral target of the same size.
  void add_target(double e11, double e12, double e22, double det_w);
};

// sigma = det S of the triangle (x, a, b), S = A W^-1 towards the equilateral triangle.
double sigma(const Vec2& x, const Vec2& a, const Vec2& b);
// Smallest sigma over the local mesh with the free node at x.
double min_sigma(const LocalMesh& local, const Vec2& x);
// Reference scale of the local mesh: the mean of |S_m|^2 / 2 (= sigma of an
// equilateral triangle of the same size), used to make epsilon and delta
// independent of the element size.
double sigma_scale(const LocalMesh& local, const Vec2& x);
// Smallest mean ratio 2 sigma / |S|^2 over the local mesh with the free node at x.
double min_quality(const LocalMesh& local, const Vec2& x);

// h(sigma) = (sigma + sqrt(sigma^2 + 4 delta^2)) / 2, eq. (2); h(sigma) = sigma when delta = 0.
double h_sigma(double sigma, double delta);

// delta from the local mesh, after Escobar et al. (the paper's ref. [9]):
// delta^2 = eps (eps - sigma_min) when sigma_min < eps, else delta = 0, with
// eps = fraction * sigma_scale (Tuning::untangle_delta). A valid,
// well-shaped local mesh keeps the pure barrier (delta = 0); a tangled one
// gets a delta that grows with the tangle.
double choose_delta(double sigma_min, double scale, double fraction = 1e-3);

struct ObjectiveValue {
  double value = 0;
  Vec2 gradient = Vec2::Zero();
  Mat2 hessian = Mat2::Zero();
};

// Phi(x) = sum_m (|S_m|^2 / (2 h(sigma_m)))^n: the n-th power of
// |K'_eta|_n of eq. (3), which has the same minimiser. With delta = 0 it is
// +infinity where some sigma_m <= 0 (the barrier of eq. 1).
double objective_value(const LocalMesh& local, const Vec2& x, int n, double delta);
// The same, but +infinity as soon as some sigma_m <= 0 even when delta > 0:
// one pass for "keep the local mesh valid" and the value.
double objective_value_if_valid(const LocalMesh& local, const Vec2& x, int n, double delta);
// The same with sigma_m > floor required: one pass for "admissible" (section
// 4.2, floor = epsilon) and the value, as the search along a curve needs.
double objective_value_if_above(const LocalMesh& local, const Vec2& x, int n, double delta,
                                double floor);
// Value, analytic gradient and Hessian.
ObjectiveValue objective(const LocalMesh& local, const Vec2& x, int n, double delta);

}  // namespace ralign
