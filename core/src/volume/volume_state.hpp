// The state a 3-D projecting/smoothing run moves: where every node is,
// what it does (its role) and where on an interface it sits, plus the log
// of the nodes the run has changed. The sibling of state/mesh_state.hpp.
//
// Roles as in 2-D (ralign/alignment_state.hpp), with "curve" read as
// "interface": OnCurve is a node on a surface (place.face, u, v) or, with
// place.curve >= 0, on one of its feature curves (place.segment, t); Pinned
// sits on a corner or prescribed point; Forced was put on the surface by a
// forced projection and is held while its neighbours untangle.
#pragma once

#include <vector>

#include "ralign/alignment_state.hpp"
#include "volume/side_memo.hpp"

namespace ralign {

struct SurfacePlace {
  int surface = -1;
  int face = -1;  // the patch, and its parameters
  double u = 0, v = 0;
  int curve = -1;  // a feature curve of the surface, and its parameter
  int segment = -1;
  double t = 0;
  int pin = -1;  // for Pinned: the index in the surface's pinned vertices
};

struct VolumeState {
  std::vector<Vec3> x;  // #V positions
  std::vector<NodeRole> role;
  std::vector<SurfacePlace> place;  // meaningful where is_curve_role(role)
  // [surface][node]: the side of each surface a node is kept on (-1, +1),
  // 0 for a node chosen to go on it, 2 for one not near it
  // (interface_choice.hpp).
  std::vector<std::vector<signed char>> keep;

  // Nodes whose position changed in this run, in the order first moved.
  std::vector<char> touched;
  std::vector<int> touched_nodes;

  // Spares the run closest-point searches; never changes a result.
  mutable SideMemo memo;

  int num_nodes() const { return static_cast<int>(x.size()); }
  bool on_surface(int v) const { return is_curve_role(role[v]); }
  bool movable(int v) const {
    return role[v] == NodeRole::Free || role[v] == NodeRole::OnCurve ||
           role[v] == NodeRole::OnBoundary;
  }
  void touch(int v) {
    if (touched[v]) return;
    touched[v] = 1;
    touched_nodes.push_back(v);
  }
};

}  // namespace ralign
