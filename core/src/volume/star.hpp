// The star of a node of a tetrahedral mesh as the local objective sees it
// (metric/tet_objective.hpp): its tetrahedra's other three vertices at the
// state's positions, with the reference shapes as targets when
// AlignOptions::target is Reference.
#pragma once

#include "metric/tet_objective.hpp"
#include "volume/volume_problem.hpp"
#include "volume/volume_state.hpp"

namespace ralign {

void star_of(const VolumeProblem& p, const VolumeState& s, int v, TetLocalMesh& out);

// The smallest sigma of v's star with v at x, against epsilon^(3/2) times
// the star's sigma scale: admissible (the paper's section 4.2) when above
// 1. A tetrahedron's sigma grows as its mean ratio to the power 3/2 (a
// triangle's as the mean ratio itself), so epsilon means in 3-D what it
// means in 2-D: the worst element of the star kept above about epsilon in
// mean ratio.
double admissibility(const TetLocalMesh& star, const Vec3& x, double epsilon);

}  // namespace ralign
