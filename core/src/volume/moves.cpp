#include "volume/moves.hpp"

#include <cmath>

#include "surfaces/patch_closest.hpp"

namespace ralign {
namespace {

// A patch's chart a little past its triangle (a quarter of it), so that a
// node can walk up to a border and over it; a point there is put back on
// the surface by the nearest point (move_on_surface).
SurfaceChart extended_chart(const SmoothSurface& s, int face) {
  return [&s, face](const Vec2& uv) {
    const PatchDerivatives d = s.derivatives(face, uv.x(), uv.y());
    ChartPoint c;
    c.x = d.x, c.xu = d.xu, c.xv = d.xv;
    c.xuu = d.xuu, c.xuv = d.xuv, c.xvv = d.xvv;
    c.has_second = true;
    c.inside = barycentric(uv.x(), uv.y()).minCoeff() >= -0.25;
    return c;
  };
}

bool on_patch(double u, double v) { return barycentric(u, v).minCoeff() >= 0.0; }

// A plane through `point` with unit normal n as a chart.
SurfaceChart plane_chart(const Vec3& point, const Vec3& n) {
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 e1 = (helper - helper.dot(n) * n).normalized(), e2 = n.cross(e1);
  return [point, e1, e2](const Vec2& uv) {
    ChartPoint c;
    c.x = point + uv.x() * e1 + uv.y() * e2;
    c.xu = e1, c.xv = e2;
    c.has_second = true;  // zero
    return c;
  };
}

CurveChart line_chart(const Vec3& point, const Vec3& dir) {
  return [point, dir](double t) {
    CurveChartPoint c;
    c.x = point + t * dir;
    c.xt = dir;
    c.has_second = true;
    return c;
  };
}

double value_of(const TetLocalMesh& star, const Vec3& x, int n) {
  return objective_value_if_valid(star, x, n, 0.0);
}

}  // namespace

MoveSettings volume_move_settings(const VolumeProblem& p) {
  MoveSettings m;
  m.n = p.options.n;
  m.max_iterations = p.tuning().move.iterations;
  m.step_tolerance = p.tuning().move.step_tolerance;
  m.untangle_delta = p.tuning().untangle_delta;
  return m;
}

bool keeps_sides(const VolumeProblem& p, const VolumeState& s, int v, const Vec3& x, int except) {
  for (const NodeSide& side : p.sides[v]) {
    const int k = side.surface;
    const signed char keep = s.keep[k][v];
    if (k == except || (keep != -1 && keep != 1)) continue;
    const double margin = 1e-6 * p.size(v);
    const double d = s.memo.distance(p.surfaces[k], v, k, x, margin);
    if (keep > 0 ? !(d > margin) : !(d < -margin)) return false;
  }
  return true;
}

OnSurface move_on_surface(const VolumeProblem& p, const TetLocalMesh& star, int k,
                          const OnSurface& from, const MoveSettings& settings) {
  const SmoothSurface& surface = p.surfaces[k];
  OnSurface at = from;
  for (int round = 0; round < 4; ++round) {
    const TetSurfaceMoveResult r =
        minimize_on_surface(star, extended_chart(surface, at.face), Vec2(at.u, at.v), settings);
    if (on_patch(r.uv.x(), r.uv.y())) return {at.face, r.uv.x(), r.uv.y(), r.x};
    // Past the border: onto the surface there, and on from that patch.
    const SurfaceHit h = surface.closest(r.x, at.face);
    const OnSurface next{h.face, h.u, h.v, h.point};
    if (next.face == at.face) return next;
    at = next;
  }
  return at;
}

double smooth_node(const VolumeProblem& p, VolumeState& s, int v, TetLocalMesh& star) {
  if (!s.movable(v)) return 0;
  star_of(p, s, v, star);
  const MoveSettings settings = volume_move_settings(p);
  const Vec3 x0 = s.x[v];
  Vec3 x = x0;
  if (s.role[v] == NodeRole::Free) {
    x = minimize_free(star, x0, settings).x;
    if (!keeps_sides(p, s, v, x)) return 0;
  } else if (s.role[v] == NodeRole::OnCurve && s.place[v].curve < 0) {
    SurfacePlace& place = s.place[v];
    const OnSurface r =
        move_on_surface(p, star, place.surface, {place.face, place.u, place.v, x0}, settings);
    x = r.x;
    const bool valid_before = min_sigma(star, x0) > 0;
    if (!keeps_sides(p, s, v, x, place.surface) ||
        (valid_before && !(value_of(star, x, settings.n) <= value_of(star, x0, settings.n))))
      return 0;
    place.face = r.face, place.u = r.u, place.v = r.v;
  } else if (s.role[v] == NodeRole::OnBoundary) {
    const BoundaryMotion& b = p.ref.boundary[v];
    if (b.kind == BoundaryMotion::Kind::Plane) {
      x = minimize_on_surface(star, plane_chart(x0, b.dir), Vec2::Zero(), settings).x;
    } else if (b.kind == BoundaryMotion::Kind::Line) {
      const double reach = 0.5 * p.size(v);
      x = minimize_on_curve(star, line_chart(x0, b.dir), 0.0, -reach, reach, settings).x;
    }
    x = onto(b, x);  // exactly on the reference boundary
    if (!keeps_sides(p, s, v, x)) return 0;
  } else {
    return 0;  // feature curves: not yet
  }
  if (x == x0) return 0;
  s.touch(v);
  s.x[v] = x;
  return (x - x0).norm();
}

}  // namespace ralign
