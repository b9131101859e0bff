// Moving one node of a 3-D run: a free node in space, a node on a surface
// over the surface's patches, a boundary node in its plane or along its
// line, each minimising the star's objective (metric/tet_local_optimizer)
// and never taking a node across a surface it is near (the node keeps the
// side it had, so no edge comes to cross a surface by smoothing).
#pragma once

#include "metric/tet_local_optimizer.hpp"
#include "volume/star.hpp"

namespace ralign {

// The vertex mover's settings from the options and tuning.
MoveSettings volume_move_settings(const VolumeProblem& p);

// Whether x keeps node v on the side it is kept on (VolumeState::keep) of
// every surface it is near (other than `except`, the one it is on), by at
// least a small margin.
bool keeps_sides(const VolumeProblem& p, const VolumeState& s, int v, const Vec3& x,
                 int except = -1);

// A point of a surface and where on it: the patch and its parameters.
struct OnSurface {
  int face = -1;
  double u = 0, v = 0;
  Vec3 x = Vec3::Zero();
};

// The best place for v on surface k from `from` (a point of it), by the
// star's objective over the patches (crossing their borders). The result
// lies on the surface exactly.
OnSurface move_on_surface(const VolumeProblem& p, const TetLocalMesh& star, int k,
                          const OnSurface& from, const MoveSettings& settings);

// One smoothing visit of node v by its role. Returns how far it moved.
double smooth_node(const VolumeProblem& p, VolumeState& s, int v, TetLocalMesh& star);

}  // namespace ralign
