// Node projection onto a surface (the paper's section 4.2 in 3-D): a node
// is projectable onto a surface when surface points lie in its feasible
// region, where its star stays valid with sigma > epsilon times the star's
// sigma scale; its place there is the one that minimises the star's
// objective (moves.hpp), found from the surface point nearest to it.
#pragma once

#include "volume/moves.hpp"

namespace ralign {

struct Projection {
  bool found = false;
  OnSurface at;
  double admissibility = 0;  // min sigma / (epsilon scale) there: > 1 is admissible
};

// The best admissible place of node v on surface k, searched within `reach`
// of v. `epsilon` is the admissibility threshold; `flattens`: none where v
// would_flatten.
Projection project_onto_surface(const VolumeProblem& p, const VolumeState& s, int v, int k,
                                double epsilon, double reach, bool flattens, TetLocalMesh& star);

// Whether v on surface k would make a tetrahedron with every node on it: a
// flat one where the surface is flat, a sliver of quality about
// (h / R)^(2/3) on a surface of curvature radius R.
bool would_flatten(const VolumeProblem& p, const VolumeState& s, int v, int k);

// Puts v at `at` on surface k (role OnCurve).
void place_on_surface(VolumeState& s, int v, int k, const OnSurface& at, NodeRole role);

}  // namespace ralign
