// The time-stepping policy: which solves a step runs and which result it
// keeps. The mechanism of a single solve is single_solve.hpp's.
//   Cold  one alignment from the reference mesh.
//   Warm  from the committed state first. A warm step that cannot align
//         falls back to a cold alignment. One that aligns but ends below
//         Tuning::quality_guard of the minimum quality it started from (a
//         chain caught in a poor place by the motion) is compared with a
//         cold alignment, and the better of the two is kept.
// Either way, a step that ends incomplete (a curve uncovered, or below
// AlignOptions::min_quality) gets one more cold solve with epsilon relaxed
// (Tuning::relaxed_epsilon), kept when it does better and leaves no sliver.
// Better: aligned beats covering every curve below the floor, which beats
// leaving a curve uncovered; between two that leave one uncovered the one
// covering more, between two below the floor the higher minimum quality.
#pragma once

#include <functional>

#include "ralign/aligner.hpp"
#include "ralign/tuning.hpp"

namespace ralign {

// A single solve of the step's curves from the committed state (Warm) or
// the reference state (Cold), with AlignOptions::epsilon times the scale.
using SolveFrom = std::function<Step(Start, double epsilon_scale)>;

// Warm only when there is a committed alignment to start from. `guard`:
// compare a warm step that dipped with a cold alignment (pointless when the
// answer does not depend on the start, AlignOptions::chain = Reference).
Step solve_step(const SolveFrom& solve, Start start, const Tuning& tuning, bool guard = true);

// Whether a warm solve's result is the step's without another solve: it
// aligned and (guard) did not dip.
bool warm_is_final(const AlignReport& warm, const Tuning& tuning, bool guard = true);

}  // namespace ralign
