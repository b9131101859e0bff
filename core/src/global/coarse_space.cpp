#include "global/coarse_space.hpp"

#include <algorithm>
#include <cmath>

#include "support/clamped_int.hpp"

namespace ralign {

Eigen::SparseMatrix<double> coarse_basis(const GlobalObjective& obj, const Eigen::VectorXd& u,
                                         const std::vector<Vec2>& x, int cells) {
  const int m = obj.num_moving();
  if (m == 0 || cells < 1) return Eigen::SparseMatrix<double>(obj.size(), 0);
  Eigen::SparseMatrix<double> P(obj.size(), 2 * (cells + 1) * (cells + 1));
  Vec2 lo = x[0], hi = x[0];
  for (int i = 1; i < m; ++i) {
    lo = lo.cwiseMin(x[i]);
    hi = hi.cwiseMax(x[i]);
  }
  const Vec2 cell = ((hi - lo) / cells).cwiseMax(1e-300);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(8 * static_cast<size_t>(obj.size()));
  for (int i = 0; i < m; ++i) {
    const Mat2 J = obj.jacobian(i, u);
    const int dofs = obj.kind(i) == GlobalObjective::Kind::Free ? 2 : 1;
    const Vec2 s = (x[i] - lo).cwiseQuotient(cell);
    // s is within [0, cells] (up to rounding) for finite positions.
    const int cx = clamped_int(s.x(), 0, cells - 1), cy = clamped_int(s.y(), 0, cells - 1);
    const double fx = std::clamp(s.x() - cx, 0.0, 1.0), fy = std::clamp(s.y() - cy, 0.0, 1.0);
    for (int corner = 0; corner < 4; ++corner) {
      const int ox = corner & 1, oy = corner >> 1;
      const double w = (ox ? fx : 1 - fx) * (oy ? fy : 1 - fy);
      if (w == 0) continue;
      const int vertex = (cy + oy) * (cells + 1) + cx + ox;
      for (int d = 0; d < dofs; ++d)
        for (int comp = 0; comp < 2; ++comp)
          if (J(comp, d) != 0)
            entries.emplace_back(obj.dof(i) + d, 2 * vertex + comp, w * J(comp, d));
    }
  }
  P.setFromTriplets(entries.begin(), entries.end());
  return P;
}

void TwoLevelPreconditioner::set_coarse(Eigen::SparseMatrix<double> basis,
                                        const Eigen::SparseMatrix<double>& H) {
  has_coarse_ = false;
  basis_ = std::move(basis);
  if (basis_.rows() != H.rows() || basis_.cols() == 0) return;
  const Eigen::SparseMatrix<double> HP = H * basis_;
  Eigen::MatrixXd A = Eigen::MatrixXd(basis_.transpose() * HP);
  // A coarse vertex no node reaches has an empty row: inert. The rest get
  // a shift of rounding's size, as H is only positive semi-definite.
  const double scale = A.diagonal().cwiseAbs().maxCoeff();
  for (Eigen::Index k = 0; k < A.rows(); ++k) A(k, k) = A(k, k) > 0 ? A(k, k) + 1e-10 * scale : 1;
  coarse_.compute(A);
  has_coarse_ = coarse_.info() == Eigen::Success;
}

Eigen::VectorXd TwoLevelPreconditioner::solve(const Eigen::VectorXd& r) const {
  Eigen::VectorXd z = diagonal_.solve(r);
  if (has_coarse_) z += basis_ * coarse_.solve(basis_.transpose() * r);
  return z;
}

}  // namespace ralign
