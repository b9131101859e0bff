// Triangle quality measures (section 3 of the paper).
//
// Mean ratio q = 2 sigma / |S|^2 with S = A W^-1 the weighted Jacobian
// towards the equilateral triangle; in the plane q = 4 sqrt(3) A / sum l^2:
// 1 for an equilateral triangle, 0 degenerate, negative when inverted.
// The condition-number quality 2 / kappa(S), kappa = |S| |S^-1|, equals q in
// the plane; the paper reports it, so it has its own function.
#pragma once

#include <utility>
#include <vector>

#include "ralign/mesh.hpp"

namespace ralign {

// Signed mean ratio of the plane triangle (a, b, c), counter-clockwise positive.
double mean_ratio(const Vec2& a, const Vec2& b, const Vec2& c);
// Unsigned mean ratio of a triangle in space, measured in its own plane.
double mean_ratio(const Vec3& a, const Vec3& b, const Vec3& c);
// Condition-number quality 2 / (|S| |S^-1|) of the plane triangle, signed like sigma.
double condition_number_quality(const Vec2& a, const Vec2& b, const Vec2& c);

// Per-triangle signed mean ratio of a plane mesh (xy coordinates).
std::vector<double> triangle_qualities(const Mesh& mesh);

// Per-triangle signed mean ratio of a mesh measured on itself: a mesh lying
// in a plane (any plane, within kPlaneTolerance of an element) in that
// plane, negative for a triangle turned against the mesh's orientation
// there; a surface each triangle in its own plane, none inverted (a surface
// alone has no orientation to be turned against: the reference's normals,
// below, tell a fold). For a mesh in z = 0, triangle_qualities.
std::vector<double> mesh_qualities(const Mesh& mesh);
// The same against a reference mesh of the same topology (an aligned mesh
// and the mesh it was aligned from): each triangle in its own plane,
// negative where it is turned against the reference triangle's normal, as
// the aligner measures a surface. Throws std::invalid_argument when the two
// have different triangles.
std::vector<double> mesh_qualities(const Mesh& mesh, const Mesh& reference);

// How far from one plane, in element sizes, a mesh's nodes may be for it to
// be a plane mesh: the rounding of coordinates written to about 7 digits.
constexpr double kPlaneTolerance = 1e-6;

// Summary of triangle qualities. A value that is not finite (from an
// overflow) counts as inverted, never in a bin; a NaN makes min, max and
// mean NaN.
struct QualitySummary {
  int count = 0;
  int inverted = 0;  // q <= 0 or not finite
  double min = 0, mean = 0, max = 0;
  std::array<int, 10>
      histogram{};  // counts of q in [0,0.1), ..., [0.9,1.0]; inverted ones not counted
};

QualitySummary summarize_quality(const std::vector<double>& q);
// The summary of q from `before`, the summary of q as it was before the
// triangles of `changes` (their qualities, from -> to) changed: the same
// figures as summarize_quality(q) without binning every triangle again.
QualitySummary summarize_quality(const std::vector<double>& q, const QualitySummary& before,
                                 const std::vector<std::pair<double, double>>& changes);
// Of mesh_qualities(mesh).
QualitySummary summarize_quality(const Mesh& mesh);

}  // namespace ralign
