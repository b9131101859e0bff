// The projecting/smoothing iteration in 3-D (the paper's sections 2-4 for a
// tetrahedral mesh and interior surfaces): sweeps that project, nearest
// first, the nodes of the edges crossing a surface onto it where their star
// admits it, and smooth the nodes near the surfaces, until no edge crosses
// a surface and nothing moves; then gap repair (epsilon relaxed around the
// edges left, then a forced projection, its neighbours untangled).
#pragma once

#include "volume/volume_problem.hpp"
#include "volume/volume_state.hpp"

namespace ralign {

struct VolumeRunStats {
  int iterations = 0;
  int iterations_to_cover = -1;  // sweeps until no edge crossed a surface (-1: never)
  int projected = 0;
  int forced = 0;
  int relaxed = 0;  // projections made with epsilon relaxed
  bool covered = false;
  int inverted = 0;
};

// The cold start of a run: reference positions; boundary nodes fixed, or
// with options.slide_boundary moving in their plane or along their line
// (corners and curved walls stay); nodes in no tetrahedron fixed.
VolumeState volume_reference_state(const TetReference& ref, const AlignOptions& options);

VolumeRunStats run_volume(const VolumeProblem& p, VolumeState& s);

// Tetrahedra of the band's nodes with sigma <= 0.
int count_inverted_near(const VolumeProblem& p, const VolumeState& s);

}  // namespace ralign
