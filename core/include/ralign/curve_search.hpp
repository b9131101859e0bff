// The constrained problem of section 4.2, eq. (7): minimise the local
// objective with the free node on a spline segment, x = Q_i(t).
#pragma once

#include "ralign/objective.hpp"
#include "ralign/spline.hpp"

namespace ralign {

struct SegmentMinimum {
  double t = 0;
  Vec2 x = Vec2::Zero();
  double value = 0;
};

// Global minimum of Phi(Q(t)) for t in [t_lo, t_hi]: dense sampling, then a
// safeguarded Newton refinement around the best sample. delta > 0 keeps Phi
// finite everywhere, so that the search sees the whole segment.
SegmentMinimum minimize_on_segment(const LocalMesh& local, const CubicSegment& seg, double t_lo,
                                   double t_hi, int n, double delta, int samples);

// The admissibility test of section 4.2: sigma_m(x) > epsilon for every
// triangle of the local mesh.
bool admissible(const LocalMesh& local, const Vec2& x, double epsilon);

}  // namespace ralign
