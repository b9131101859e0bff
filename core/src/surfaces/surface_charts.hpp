// Charts of a smooth surface and of its feature curves for the constrained
// vertex mover (metric/tet_local_optimizer.hpp): a node on a patch moves in
// that patch's (u, v), a node on a feature curve in its segment's t.
#pragma once

#include "metric/tet_local_optimizer.hpp"
#include "surfaces/smooth_surface.hpp"

namespace ralign {

// Patch `face` of s, (u, v) inside its closed triangle, with second
// derivatives. s must outlive the chart.
SurfaceChart patch_chart(const SmoothSurface& s, int face);

// Segment `segment` of c, t in [0, 1], with second derivatives. c must
// outlive the chart.
CurveChart segment_chart(const SpaceCurve& c, int segment);

}  // namespace ralign
