// What a 3-D run reads and never changes: the reference mesh, the options,
// the smooth surfaces, and the band of nodes near them that the run may
// move. The sibling of sweep/problem.hpp.
#pragma once

#include <vector>

#include "ralign/options.hpp"
#include "ralign/stop_check.hpp"
#include "surfaces/smooth_surface.hpp"
#include "volume/tet_reference.hpp"

namespace ralign {

// A node's signed distance to one surface (negative inside a closed one,
// on the side the normals point away from for an open one).
struct NodeSide {
  int surface = -1;
  double distance = 0;
};

struct VolumeProblem {
  const TetReference& ref;
  const AlignOptions& options;
  const std::vector<SmoothSurface>& surfaces;
  // The nodes near some surface (within twice their longest edge of it in
  // the reference), ascending: the only ones a run moves, and the surfaces
  // each is near, with its reference distance.
  std::vector<int> band;
  std::vector<char> in_band;                 // #V
  std::vector<std::vector<NodeSide>> sides;  // #V, empty off the band
  const StopCheck* stop = nullptr;

  VolumeProblem(const TetReference& ref, const AlignOptions& options,
                const std::vector<SmoothSurface>& surfaces);

  const Tuning& tuning() const { return options.tuning; }
  double size(int v) const { return ref.node_size[v]; }
  int num_nodes() const { return ref.num_nodes(); }
};

}  // namespace ralign
