#include "hand_run.hpp"

#include <cmath>
#include <limits>

namespace ralign::test {

HandRun::HandRun(Mesh mesh, const std::vector<CurveSpec>& specs, AlignOptions o,
                 const AlignmentState* from)
    : ref(std::move(mesh)),
      options(o),
      geometry(make_geometry(ref, specs.empty() ? CurvePlane{} : specs.front().plane,
                             options.tuning, options.target)),
      curves(build_curves(specs)),
      index(curves),
      start(from ? *from : reference_state(ref, options)),
      problem(ref, options, *geometry, curves, index, start),
      state(mesh_state_from(start)),
      schedule(ref.num_nodes()) {
  geometry->load(state, start.positions);
}

void HandRun::put_on_curve(int v, int c, int segment, double t) {
  geometry->place(state, v, curves[c].segments[segment].eval(t));
  state.role[v] = NodeRole::OnCurve;
  state.place[v] = {c, segment, t, -1};
}

Mesh hexagon(double r) {
  Mesh m;
  m.nodes.push_back(Vec3::Zero());
  for (int k = 0; k < 6; ++k)
    m.nodes.emplace_back(r * std::cos(k * M_PI / 3), r * std::sin(k * M_PI / 3), 0.0);
  for (int k = 0; k < 6; ++k) m.triangles.push_back({0, 1 + k, 1 + (k + 1) % 6});
  return m;
}

CurveSpec circle(const std::string& id, const Vec2& centre, double r, int points) {
  CurveSpec c;
  c.id = id;
  c.closed = true;
  for (int k = 0; k < points; ++k) {
    const double a = 2 * M_PI * k / points;
    c.points.push_back(centre + r * Vec2(std::cos(a), std::sin(a)));
  }
  return c;
}

CurveSpec open_curve(const std::string& id, std::vector<Vec2> points) {
  CurveSpec c;
  c.id = id;
  c.points = std::move(points);
  return c;
}

double distance_to_curve(const Curve& c, const Vec2& x) {
  double d = std::numeric_limits<double>::infinity();
  for (const CubicSegment& s : c.segments) d = std::min(d, (s.eval(s.closest_t(x)) - x).norm());
  return d;
}

}  // namespace ralign::test
