#include "curves/curve_search.hpp"

#include <algorithm>
#include <cmath>

namespace ralign {
namespace {

struct Sample {
  double t, value;
};

// The triangles close around the node (an interior node): every outer
// vertex b of one triangle is the vertex a of another.
bool closed_star(const LocalMesh& local) {
  for (int m = 0; m < local.size(); ++m) {
    bool found = false;
    for (int k = 0; k < local.size() && !found; ++k) found = local.a[k] == local.b[m];
    if (!found) return false;
  }
  return local.size() > 0;
}

// Best sample among the admissible ones (sigma_m > epsilon), in one pass
// a sample that stops at the first triangle below epsilon.
Sample best_sample(const LocalMesh& local, const CubicSegment& seg, double lo, double hi, int n,
                   double delta, double eps, int samples, double& spacing) {
  spacing = (hi - lo) / std::max(1, samples - 1);
  Sample best{lo, std::numeric_limits<double>::infinity()};
  // Where every sigma_m > 0 the node of a closed star is inside the star's
  // polygon: samples outside the polygon's box are skipped without looking
  // at a triangle.
  const bool inside_only = eps >= 0 && closed_star(local);
  Box2 star;
  if (inside_only)
    for (int m = 0; m < local.size(); ++m) star.extend(local.a[m]);
  for (int k = 0; k < samples; ++k) {
    const double t = samples == 1 ? lo : lo + k * spacing;
    const Vec2 x = seg.eval(t);
    if (inside_only && !star.contains(x)) continue;
    const double v = objective_value_if_above(local, x, n, delta, eps);
    if (v < best.value) best = {t, v};
  }
  return best;
}

// Newton on g(t) = Phi(Q(t)) within [a, b], keeping the best value seen
// among the admissible places (sigma_m > eps): the start is one, and a
// step that leaves them is cut back like one that does not descend.
Sample refine(const LocalMesh& local, const CubicSegment& seg, Sample s, double a, double b, int n,
              double delta, double eps) {
  auto value_at = [&](double t) {
    return objective_value_if_above(local, seg.eval(t), n, delta, eps);
  };
  for (int it = 0; it < 8; ++it) {
    const Vec2 x = seg.eval(s.t), d1 = seg.d1(s.t), d2 = seg.d2(s.t);
    const ObjectiveValue v = objective(local, x, n, delta);
    if (!std::isfinite(v.value)) break;
    const double g1 = v.gradient.dot(d1);
    const double g2 = d1.dot(v.hessian * d1) + v.gradient.dot(d2);
    double t = g2 > 0 ? s.t - g1 / g2 : (g1 > 0 ? a : b);
    t = std::clamp(t, a, b);
    double value = value_at(t);
    // Bisect back towards the current point until the value drops.
    for (int k = 0; k < 10 && !(value < s.value); ++k) {
      t = 0.5 * (t + s.t);
      value = value_at(t);
    }
    if (!(value < s.value)) break;
    const double moved = std::abs(t - s.t);
    s = {t, value};
    if (moved < 1e-3 * (b - a))
      break;  // a thousandth of the bracket: far below the sweep's tolerance
  }
  return s;
}

}  // namespace

SegmentMinimum minimize_on_segment(const LocalMesh& local, const CubicSegment& seg, double t_lo,
                                   double t_hi, int n, double delta, int samples, double eps) {
  double spacing = 0;
  Sample s = best_sample(local, seg, t_lo, t_hi, n, delta, eps, samples, spacing);
  if (std::isfinite(s.value))
    s = refine(local, seg, s, std::max(t_lo, s.t - spacing), std::min(t_hi, s.t + spacing), n,
               delta, eps);
  return {s.t, seg.eval(s.t), s.value};
}

bool admissible(const LocalMesh& local, const Vec2& x, double epsilon) {
  return min_sigma(local, x) > epsilon;  // with the surface metric, if any
}

}  // namespace ralign
