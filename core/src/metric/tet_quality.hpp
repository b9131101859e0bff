// Tetrahedron quality: the mean ratio, the 3-D sibling of quality.hpp's.
//
// With A = [b - a, c - a, d - a] the tetrahedron's edge matrix and W the unit
// regular tetrahedron's, S = A W^-1 is the weighted Jacobian towards the
// regular tetrahedron and
//   sigma = det S = 6 sqrt(2) V,   |S|^2 = (1/2) sum of the six l_ij^2,
//   q = 3 sigma^(2/3) / |S|^2  =  12 (3 |V|)^(2/3) / sum l_ij^2,
// 1 for the regular tetrahedron, 0 for a flat one; negative (-|q|) when the
// tetrahedron is inverted (V < 0).
#pragma once

#include <vector>

#include "ralign/tet_mesh.hpp"

namespace ralign {

// sigma = det S of the tetrahedron (a, b, c, d).
double tet_sigma(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
// |S|^2, the squared Frobenius norm of S.
double tet_frobenius2(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Mean ratio 3 sigma^(2/3) / |S|^2 from sigma and |S|^2, signed like sigma.
double mean_ratio_of(double sigma, double frobenius2);

// Signed mean ratio of the tetrahedron (a, b, c, d).
double mean_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// Per-tetrahedron signed mean ratio of a mesh (#T).
std::vector<double> tet_qualities(const TetMesh& mesh);

}  // namespace ralign
