// Node projection onto the curves (section 4.2): the projectable test, the
// best admissible position over the candidate segments, sliding of on-curve
// nodes along their curve, and extraction of nodes no longer admissible.
#pragma once

#include <vector>

#include "ralign/workspace.hpp"

namespace ralign {

struct CurveCandidate {
  int curve = -1, segment = -1;
  double t = 0;
  Vec2 x = Vec2::Zero();
  double value = 0;
};

// epsilon of the admissibility test for node v: options.epsilon times the
// local sigma scale, relaxed near gaps by eps_scale[v].
double admissible_epsilon(const Workspace& ws, int v, const LocalMesh& local);

// Best admissible position of node v over every segment whose Bezier box
// meets R_q (eq. 7 over all candidates); false when v is not projectable.
bool best_projection(const Workspace& ws, int v, const LocalMesh& local, CurveCandidate& best,
                     std::vector<SegmentRef>& scratch);

// Best admissible position of on-curve node v on its own curve strictly
// between the curve keys lo and hi of its neighbours in curve order.
bool best_slide(const Workspace& ws, int v, const LocalMesh& local, double lo, double hi,
                CurveCandidate& best, std::vector<SegmentRef>& scratch);

// Best position of node v on curve c strictly between the keys lo and hi
// that is admissible with the given epsilon.
bool best_in_interval(const Workspace& ws, int v, const LocalMesh& local, int c, double lo,
                      double hi, double eps, CurveCandidate& best);

// Minimum of the modified objective (delta > 0) for node v over the curve
// keys (lo, hi) of curve c, admissible or not: the place of a forced
// projection (section 4.3).
CurveCandidate forced_position(const Workspace& ws, int v, int c, double lo, double hi);

}  // namespace ralign
