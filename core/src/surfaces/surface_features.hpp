// The sharp features of a surface triangulation: feature edges (dihedral
// angle above the feature angle, listed explicitly, or on the border), the
// feature curves they chain into and the corners where curves end or turn
// sharply.
#pragma once

#include <array>
#include <vector>

#include "ralign/surface_spec.hpp"
#include "surfaces/space_curve.hpp"
#include "surfaces/surface_edges.hpp"

namespace ralign {

// A maximal chain of feature edges whose inner vertices have exactly two
// feature edges: open from corner to corner (possibly the same vertex), or
// a closed loop. Its spline has corners where the chain turns by more than
// the feature angle.
struct FeatureCurve {
  std::vector<int> vertices;  // triangulation vertices in curve order
  bool closed = false;
  SpaceCurve curve;  // through those vertices
};

// Where a face edge lies on a feature curve: segment `segment` of curve
// `curve`, which runs against the face edge's direction when reversed.
struct EdgeOnCurve {
  int curve = -1;
  int segment = -1;
  bool reversed = false;
};

struct SurfaceFeatures {
  std::vector<std::array<char, 3>> is_feature;       // #F, per face edge k
  std::vector<std::array<EdgeOnCurve, 3>> on_curve;  // #F, per face edge k
  std::vector<FeatureCurve> curves;
  // Vertices where a number of feature edges other than two meet, or where
  // a feature curve turns by more than the feature angle; ascending.
  std::vector<int> corners;
};

// tri is the oriented triangulation of spec (check_surface passed).
SurfaceFeatures find_features(const Mesh& tri, const SurfaceEdges& edges, const SurfaceSpec& spec);

}  // namespace ralign
