// The vertex mover: minimises the local objective for one free node.
// Newton's method with a Hessian shift when it is not positive definite and
// a backtracking (Armijo) line search; steepest descent as the fallback.
// A step that would invert a valid local mesh is never accepted.
#pragma once

#include "metric/objective.hpp"

namespace ralign {

struct MoveResult {
  Vec2 x;        // the new position (x0 when nothing better was found)
  double value;  // objective there
  int iterations;
  bool untangled;  // the local mesh was tangled at x0 and is valid at x
};

// Defaults: Tuning::Move and Tuning::untangle_delta (tuning.hpp).
struct MoveSettings {
  int n = 1;
  int max_iterations = 3;        // a sweep revisits the node, so a few Newton steps suffice
  double step_tolerance = 1e-6;  // relative to the local size
  double untangle_delta = 1e-3;  // of choose_delta, relative to the local sigma scale
};

// Free node in the plane.
MoveResult minimize_free(const LocalMesh& local, const Vec2& x0, const MoveSettings& s);

// Node restricted to the line x0 + s * direction (sliding along a straight
// boundary), with s in [s_lo, s_hi].
MoveResult minimize_on_line(const LocalMesh& local, const Vec2& x0, const Vec2& direction,
                            double s_lo, double s_hi, const MoveSettings& s);

}  // namespace ralign
