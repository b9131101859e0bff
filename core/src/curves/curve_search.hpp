// The constrained problem of section 4.2, eq. (7): minimise the local
// objective with the free node on a spline segment, x = Q_i(t).
#pragma once

#include <limits>

#include "metric/objective.hpp"
#include "ralign/spline.hpp"

namespace ralign {

struct SegmentMinimum {
  double t = 0;
  Vec2 x = Vec2::Zero();
  double value = 0;
};

// Minimum of Phi(Q(t)) for t in [t_lo, t_hi] among the samples where every
// sigma_m > eps (pass -infinity for no restriction), then a safeguarded
// Newton refinement around the best one that keeps sigma_m > eps. delta > 0
// keeps Phi finite everywhere. value is +infinity when no sample qualifies.
SegmentMinimum minimize_on_segment(const LocalMesh& local, const CubicSegment& seg, double t_lo,
                                   double t_hi, int n, double delta, int samples,
                                   double eps = -std::numeric_limits<double>::infinity());

// The admissibility test of section 4.2: sigma_m(x) > epsilon for every
// triangle of the local mesh, sigma measured with the local mesh's metric
// (on a surface, on the surface, like the epsilon it is compared with).
bool admissible(const LocalMesh& local, const Vec2& x, double epsilon);

}  // namespace ralign
