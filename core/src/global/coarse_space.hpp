// A two-level preconditioner for the global phase's conjugate gradients.
// Diagonal scaling reaches only the short waves of a Newton step. When the
// boundary slides, the step is a shear of the whole grid, and CG with the
// diagonal alone needs hundreds of iterations to build it. The coarse level
// adds the long waves: a bilinear displacement field on a few cells over
// the moving nodes, seen through each node's own degrees of freedom (a
// sliding node takes the field's component along its path):
//   M^-1 r = D^-1 r + P (P^T H P)^-1 P^T r
// (additive, so M is symmetric positive definite when H is).
#pragma once

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <vector>

#include "global/global_objective.hpp"

namespace ralign {

// The coarse basis P (degrees of freedom x 2 per coarse vertex) of a
// cells x cells grid over the bounding box of the moving nodes at x: each
// row the bilinear weights of its node times d position / d u.
Eigen::SparseMatrix<double> coarse_basis(const GlobalObjective& obj, const Eigen::VectorXd& u,
                                         const std::vector<Vec2>& x, int cells);

// Eigen's preconditioner interface: ConjugateGradient calls compute() with
// the matrix (the diagonal is taken from it each time) and solve() each
// iteration. The coarse level is built by set_coarse() only, from the
// matrix given then, so that a Newton run can keep it over its steps.
class TwoLevelPreconditioner {
 public:
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };

  TwoLevelPreconditioner() = default;

  // P and P^T H P. Without it (or when P^T H P is not positive definite):
  // the diagonal alone.
  void set_coarse(Eigen::SparseMatrix<double> basis, const Eigen::SparseMatrix<double>& H);
  bool has_coarse() const { return has_coarse_; }

  template <class Mat>
  TwoLevelPreconditioner& analyzePattern(const Mat&) {
    return *this;
  }
  template <class Mat>
  TwoLevelPreconditioner& factorize(const Mat& m) {
    diagonal_.factorize(m);
    return *this;
  }
  template <class Mat>
  TwoLevelPreconditioner& compute(const Mat& m) {
    return factorize(m);
  }

  Eigen::VectorXd solve(const Eigen::VectorXd& r) const;
  Eigen::ComputationInfo info() const { return Eigen::Success; }

 private:
  Eigen::DiagonalPreconditioner<double> diagonal_;  // Eigen's, as CG's default
  Eigen::SparseMatrix<double> basis_;
  Eigen::LLT<Eigen::MatrixXd> coarse_;
  bool has_coarse_ = false;
};

}  // namespace ralign
