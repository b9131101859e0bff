#include "metric/tet_quality.hpp"

#include <cmath>

namespace ralign {
namespace {

// det W of the unit regular tetrahedron is 1 / sqrt(2), so det S = sqrt(2) det A.
const double kSqrt2 = std::sqrt(2.0);

}  // namespace

double tet_sigma(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return kSqrt2 * (b - a).dot((c - a).cross(d - a));
}

double tet_frobenius2(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  // (W^T W)^-1 = 2 I - J / 2 turns sum_ij (W^T W)^-1_ij e_i . e_j into half
  // the sum of the squared edge lengths.
  return 0.5 * ((b - a).squaredNorm() + (c - a).squaredNorm() + (d - a).squaredNorm() +
                (c - b).squaredNorm() + (d - b).squaredNorm() + (d - c).squaredNorm());
}

double mean_ratio_of(double sigma, double frobenius2) {
  const double q = 3.0 * std::cbrt(sigma * sigma) / frobenius2;
  return sigma < 0.0 ? -q : q;
}

double mean_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return mean_ratio_of(tet_sigma(a, b, c, d), tet_frobenius2(a, b, c, d));
}

std::vector<double> tet_qualities(const TetMesh& mesh) {
  std::vector<double> q(mesh.tets.size());
  for (int t = 0; t < mesh.num_tets(); ++t) {
    const Tet& k = mesh.tets[t];
    q[t] = mean_ratio(mesh.nodes[k[0]], mesh.nodes[k[1]], mesh.nodes[k[2]], mesh.nodes[k[3]]);
  }
  return q;
}

}  // namespace ralign
