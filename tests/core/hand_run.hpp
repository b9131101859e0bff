// A projecting/smoothing run set up by hand on a small mesh, as
// single_solve sets one up, so that a test can call one module of the
// middle layer (projection, sweep, gap repair, pins, coverage, warm start)
// and look at what it did.
#pragma once

#include <memory>
#include <vector>

#include "curves/segment_index.hpp"
#include "geometry/geometry.hpp"
#include "ralign/curve_spec.hpp"
#include "state/mesh_state.hpp"
#include "state/reference_mesh.hpp"
#include "state/schedule.hpp"
#include "sweep/problem.hpp"

namespace ralign::test {

struct HandRun {
  ReferenceMesh ref;
  AlignOptions options;
  std::unique_ptr<Geometry> geometry;
  std::vector<Curve> curves;
  SegmentIndex index;
  AlignmentState start;
  Problem problem;
  MeshState state;
  Schedule schedule;

  // From the reference state (cold), or from `from` (a warm start).
  HandRun(Mesh mesh, const std::vector<CurveSpec>& specs, AlignOptions o = {},
          const AlignmentState* from = nullptr);

  // Puts node v on curve c at (segment, t), as a projection would.
  void put_on_curve(int v, int c, int segment, double t);
  Vec2 pos(int v) const { return state.pos[v]; }
};

// A regular hexagon of radius r around node 0 (nodes 1..6 on the ring,
// counter-clockwise from angle 0): six triangles, node 0 the only interior one.
Mesh hexagon(double r = 1.0);
// A closed curve through `points` points of the circle of radius r.
CurveSpec circle(const std::string& id, const Vec2& centre, double r, int points);
// An open curve through the points given.
CurveSpec open_curve(const std::string& id, std::vector<Vec2> points);
// Distance from x to curve c (its closest segment point).
double distance_to_curve(const Curve& c, const Vec2& x);

}  // namespace ralign::test
