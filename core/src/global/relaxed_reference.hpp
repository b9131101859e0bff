// AlignOptions::relax_reference: the reference mesh relaxed once, before
// any curve, by the global phase (global_smoothing.hpp) over the whole mesh
// with no curve at all, so that every solve starts from the objective's own
// minimum rather than from the mesh as drawn. A right-triangle grid aimed at
// equilateral triangles must shear as a whole to get there: on TMOP's
// circle that shear is most of a global solve's Newton steps, and it is the
// same at every step. Done once per Aligner, it leaves the solves the
// curves' own work.
#pragma once

#include <optional>

#include "ralign/mesh.hpp"
#include "ralign/options.hpp"
#include "state/reference_mesh.hpp"

namespace ralign {

// Whether relaxing can change the mesh: a plane mesh aimed at the ideal
// triangle (a reference target is met by the reference mesh itself, and a
// surface keeps the local phase only).
bool relaxes(const ReferenceMesh& ref, const AlignOptions& options);

// The reference mesh at the global objective's minimum without curves
// (options.n; boundary nodes sliding when options.slide_boundary, corners
// and fixed nodes staying), or nothing when relaxes() is false. Its
// triangles are the reference's; no triangle of it is inverted unless the
// reference's were and could not be untangled (then the reference as it is).
std::optional<Mesh> relaxed_mesh(const ReferenceMesh& ref, const AlignOptions& options);

}  // namespace ralign
