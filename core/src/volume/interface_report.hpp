// How the mesh follows each surface, measured on the state (report.hpp's
// SurfaceReport): the mesh faces on the surface, their topology against the
// input's, the tetrahedra and edges that still cross it.
#pragma once

#include "ralign/report.hpp"
#include "volume/volume_problem.hpp"
#include "volume/volume_state.hpp"

namespace ralign {

SurfaceReport surface_report(const VolumeProblem& p, const VolumeState& s, int k);

// Aligned to the surface: watertight with the input's topology, nothing
// crossing it, every pinned point a node.
bool surface_aligned(const SurfaceReport& r);

// Euler characteristic V - E + F of a triangulation.
int euler_characteristic(const Mesh& triangulation);

}  // namespace ralign
