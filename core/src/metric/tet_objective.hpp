// The local objective of a free node of a tetrahedral mesh, the 3-D sibling
// of objective.hpp, after Escobar, Rodriguez, Montenegro, Montero, Cascon,
// "Simultaneous untangling and smoothing of tetrahedral meshes", CMAME 192
// (2003): the mean-ratio objective of the node's star with sigma replaced by
// h(sigma) (the paper's eq. 2), so that a tangled star can be untangled:
//   K(x) = sum_m ( |S_m|^2 / (3 h(sigma_m)^(2/3)) )^n,
// the n-th power of the 3-D |K'|_n (same minimiser). Each term is 1 / q_m
// for delta = 0: 1 for the regular tetrahedron, larger for any other shape.
#pragma once

#include <vector>

#include "metric/objective.hpp"
#include "ralign/types.hpp"

namespace ralign {

// The star of a free node x: for each tetrahedron around it, its other three
// vertices (a, b, c), ordered so that (x, a, b, c) is positively oriented
// when the tetrahedron is valid.
//
// Optionally a target per tetrahedron: W is then the tetrahedron's own
// reference shape (its edges from the free node, in the order a, b, c)
// instead of the regular one, so S = I at the reference and a graded mesh
// keeps its grading. |S|^2 = sum_ij (W^T W)^-1_ij e_i . e_j and det S =
// det[e1 e2 e3] / det W, e_i the edges from x: the objective needs only
// (W^T W)^-1 and 1 / det W, as the 2-D LocalMesh::add_target.
struct TetLocalMesh {
  std::vector<Vec3> a, b, c;
  std::vector<Mat3> target;   // (W^T W)^-1: empty, or one per tetrahedron
  std::vector<double> det_r;  // 1 / det W, with target
  int size() const { return static_cast<int>(a.size()); }
  void add(const Vec3& va, const Vec3& vb, const Vec3& vc) {
    a.push_back(va);
    b.push_back(vb);
    c.push_back(vc);
  }
  void clear() {
    a.clear();
    b.clear();
    c.clear();
    target.clear();
    det_r.clear();
  }
  // The reference tetrahedron from the Gram matrix of its edges from the
  // free node, W^T W (any frame), and det W; a flat or inverted one gets
  // the regular target of the same size.
  void add_target(const Mat3& gram, double det_w);
  // The same from the reference edges themselves.
  void add_target(const Vec3& e1, const Vec3& e2, const Vec3& e3);
};

// sigma = det S of the tetrahedron (x, a, b, c) towards the regular tetrahedron.
double sigma(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c);
// Smallest sigma over the star with the free node at x.
double min_sigma(const TetLocalMesh& local, const Vec3& x);
// Reference scale of the star: the mean over its tetrahedra of the sigma a
// regular tetrahedron with the same |S|^2 has, (|S_m|^2 / 3)^(3/2): what
// epsilon and delta (choose_delta) are relative to.
double sigma_scale(const TetLocalMesh& local, const Vec3& x);
// Smallest mean ratio 3 sigma^(2/3) / |S|^2 (signed) over the star at x.
double min_quality(const TetLocalMesh& local, const Vec3& x);

struct TetObjectiveValue {
  double value = 0;
  Vec3 gradient = Vec3::Zero();
  Mat3 hessian = Mat3::Zero();
};

// K(x); with delta = 0 it is +infinity where some sigma_m <= 0 (the barrier).
double objective_value(const TetLocalMesh& local, const Vec3& x, int n, double delta);
// The same, but +infinity as soon as some sigma_m <= 0 even when delta > 0.
double objective_value_if_valid(const TetLocalMesh& local, const Vec3& x, int n, double delta);
// The same with sigma_m > floor required (admissible, the paper's section 4.2).
double objective_value_if_above(const TetLocalMesh& local, const Vec3& x, int n, double delta,
                                double floor);
// Value, analytic gradient and Hessian.
TetObjectiveValue objective(const TetLocalMesh& local, const Vec3& x, int n, double delta);

}  // namespace ralign
