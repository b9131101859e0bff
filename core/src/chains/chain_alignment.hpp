// Alignment to the chains of reference_chain.hpp: each chain node is put
// on its curve (a pinned one on its point), every other node is let go,
// and the global phase untangles and smooths the mesh with the chain
// nodes sliding along their curves. The result depends on the curves and
// the reference mesh only (to the solver's tolerance), not on the state
// it started from: that only makes it faster.
#pragma once

#include "chains/reference_chain.hpp"
#include "state/mesh_state.hpp"
#include "sweep/problem.hpp"
#include "sweep/projecting_smoothing.hpp"

namespace ralign {

// The nodes that may take a curve: those not fixed and not on the boundary.
std::vector<char> chain_candidates(const std::vector<NodeRole>& role);

// s: the starting state (its positions the first guess). RunStats as a
// projecting/smoothing run reports them; covered and inverted say whether
// it worked (s is then valid and covers every curve).
RunStats align_to_chains(const Problem& p, MeshState& s, const ReferenceChains& chains);

}  // namespace ralign
