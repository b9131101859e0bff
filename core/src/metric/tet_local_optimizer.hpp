// The vertex mover of tetrahedral meshes, the 3-D sibling of
// local_optimizer.hpp: minimises the star's objective (tet_objective.hpp)
// for one node by Newton's method with the Hessian shifted where it is not
// positive definite, Armijo backtracking, steepest descent as the fallback,
// and at most MoveSettings::max_iterations steps a call. A step that would
// invert a valid star is never accepted.
//
// A node on a surface or a curve moves in the parameters of a chart of it,
// x = P(u, v) or x = C(t) (Mesquite's MeshDomain, as a chart): the step is
// Newton's in the tangent plane, J^T H J d = -J^T g with J = [P_u P_v]
// (plus the curvature term g . P_uu when the chart gives second
// derivatives; Gauss-Newton without), and the new position is P(uv + d),
// the chart's own point: the node stays on the surface exactly.
#pragma once

#include <functional>

#include "metric/local_optimizer.hpp"
#include "metric/tet_objective.hpp"

namespace ralign {

struct TetMoveResult {
  Vec3 x;        // the new position (x0 when nothing better was found)
  double value;  // objective there
  int iterations;
  bool untangled;  // the star was tangled at x0 and is valid at x
};

// Free node in space.
TetMoveResult minimize_free(const TetLocalMesh& local, const Vec3& x0, const MoveSettings& s);

// A point of a surface chart and its derivatives.
struct ChartPoint {
  Vec3 x = Vec3::Zero(), xu = Vec3::Zero(), xv = Vec3::Zero();
  Vec3 xuu = Vec3::Zero(), xuv = Vec3::Zero(), xvv = Vec3::Zero();  // with has_second
  bool has_second = false;
  bool inside = true;  // false: (u, v) is outside the chart's domain
};
using SurfaceChart = std::function<ChartPoint(const Vec2& uv)>;

struct TetSurfaceMoveResult {
  Vec2 uv;  // the chart parameters of x
  Vec3 x;
  double value;
  int iterations;
  bool untangled;
};

// Node on the surface x = chart(uv), from uv0.
TetSurfaceMoveResult minimize_on_surface(const TetLocalMesh& local, const SurfaceChart& chart,
                                         const Vec2& uv0, const MoveSettings& s);

// A point of a curve chart and its derivatives.
struct CurveChartPoint {
  Vec3 x = Vec3::Zero(), xt = Vec3::Zero();
  Vec3 xtt = Vec3::Zero();  // with has_second
  bool has_second = false;
  bool inside = true;
};
using CurveChart = std::function<CurveChartPoint(double t)>;

struct TetCurveMoveResult {
  double t;
  Vec3 x;
  double value;
  int iterations;
  bool untangled;
};

// Node on the curve x = chart(t), t in [t_lo, t_hi], from t0.
TetCurveMoveResult minimize_on_curve(const TetLocalMesh& local, const CurveChart& chart, double t0,
                                     double t_lo, double t_hi, const MoveSettings& s);

}  // namespace ralign
