// A curve as a user gives it (the curve document of shared/bench/README.md):
// interpolating points, open or closed, corner and prescribed indices.
#pragma once

#include <string>
#include <vector>

#include "ralign/types.hpp"

namespace ralign {

// The plane P a curve is drawn in (section 2): C(u) is Q(u) lifted from P
// onto the surface along P's normal. Default: z = 0 with normal +z.
struct CurvePlane {
  Vec3 origin{0, 0, 0};
  Vec3 normal{0, 0, 1};
  bool operator==(const CurvePlane& o) const { return origin == o.origin && normal == o.normal; }
};

struct CurveSpec {
  std::string id;            // unique within a document
  std::vector<Vec2> points;  // interpolating points, at least 2
  bool closed = false;
  std::vector<int> corners;     // the spline is broken at these point indices
  std::vector<int> prescribed;  // a mesh node must sit exactly on these points
  CurvePlane plane;             // the plane the points are given in
};

struct CurveDocument {
  std::vector<CurveSpec> curves;  // each with the document's plane unless it names its own
  long step = 0;                  // streams only
  double time = 0;                // streams only
};

// Validates a document: every curve has >= 2 points (>= 3 if closed), finite
// coordinates, no repeated consecutive points (closer than 1e-12 of the
// curve's size; for a closed curve, last and first count as consecutive, so a
// closed curve must not repeat its first point at the end), corner and
// prescribed indices in range, ids non-empty and unique, no curve crossing
// itself (the polygon of its points; a figure eight is two curves that meet,
// and the message names the place). Throws CurveError
// naming the curve id (its index if the id is empty) and the point index.
void check_curves(const std::vector<CurveSpec>& curves);

}  // namespace ralign
