// Node projection onto the curves (section 4.2): the projectable test, the
// best admissible position over the candidate segments, the search along a
// node's own curve, and the place of a forced projection (section 4.3).
// Everything here only looks: the sweep and the gap repair move the nodes.
#pragma once

#include <vector>

#include "state/mesh_state.hpp"
#include "state/schedule.hpp"
#include "sweep/problem.hpp"

namespace ralign {

struct CurveCandidate {
  int curve = -1, segment = -1;
  double t = 0;
  Vec2 x = Vec2::Zero();
  double value = 0;
};

// epsilon of the admissibility test for node v: options.epsilon times the
// local sigma scale, relaxed near gaps by the schedule's eps_scale[v].
double admissible_epsilon(const Problem& p, const MeshState& s, const Schedule& sched, int v,
                          const LocalMesh& local);

// Best admissible position of node v over every segment whose Bezier box
// meets R_q (eq. 7 over all candidates); false when v is not projectable.
bool best_projection(const Problem& p, const MeshState& s, const Schedule& sched, int v,
                     const LocalMesh& local, CurveCandidate& best,
                     std::vector<SegmentRef>& scratch);

// Best admissible position of on-curve node v on its own curve strictly
// between the curve keys lo and hi of its neighbours in curve order, on the
// segments near it.
bool best_on_own_curve(const Problem& p, const MeshState& s, const Schedule& sched, int v,
                       const LocalMesh& local, double lo, double hi, CurveCandidate& best,
                       std::vector<SegmentRef>& scratch);

// Best position of node v on curve c strictly between the keys lo and hi
// that is admissible with the given epsilon.
bool best_in_interval(const Problem& p, const MeshState& s, int v, const LocalMesh& local, int c,
                      double lo, double hi, double eps, CurveCandidate& best);

// Minimum of the modified objective (delta > 0) for node v over the curve
// keys (lo, hi) of curve c, admissible or not: the place of a forced
// projection (section 4.3). curve < 0 when the interval is empty.
CurveCandidate forced_position(const Problem& p, const MeshState& s, int v, int c, double lo,
                               double hi);

}  // namespace ralign
