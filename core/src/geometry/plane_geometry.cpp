// A plane mesh: nodes live in its plane, which is also the curves' plane:
// z = c in x and y, or a tilted plane in its frame's coordinates.
#include "geometry/plane_geometry.hpp"

#include <cmath>
#include <sstream>

#include "geometry/curve_network.hpp"
#include "ralign/errors.hpp"

namespace ralign {

PlaneGeometry::PlaneGeometry(const ReferenceMesh& ref, const Tuning& tuning)
    : ref_(ref), boundary_snap_(tuning.boundary_snap) {}

Vec2 PlaneGeometry::in_plane(const Vec3& x) const {
  return ref_.frame ? ref_.frame->to_plane(x) : Vec2(x.head<2>());
}

Chart PlaneGeometry::chart_of(const MeshState&, int) const { return {}; }

Vec2 PlaneGeometry::local_mesh(const MeshState& s, int v, const Chart&, LocalMesh& out) const {
  out.clear();
  const Topology& topo = ref_.topo;
  for (const int* f = topo.triangles_begin(v); f != topo.triangles_end(v); ++f) {
    const Triangle& t = ref_.mesh.triangles[*f];
    const int k = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    out.a.push_back(s.pos[t[(k + 1) % 3]]);
    out.b.push_back(s.pos[t[(k + 2) % 3]]);
    if (target == Target::Reference) add_reference_target(ref_, *f, v, out);
  }
  return s.pos[v];
}

bool PlaneGeometry::place(MeshState& s, int v, const Chart&, const Vec2& x) const {
  s.touch(v);
  s.pos[v] = x;
  return true;
}

void PlaneGeometry::put(MeshState& s, int v, const Vec3& x) const {
  s.touch(v);
  s.pos[v] = in_plane(x);
}

void PlaneGeometry::load(MeshState& s, const std::vector<Vec3>& positions) const {
  s.pos.resize(positions.size());
  for (size_t v = 0; v < positions.size(); ++v) s.pos[v] = in_plane(positions[v]);
  s.pos3.clear();
  s.face.clear();
}

void PlaneGeometry::load_node(MeshState& s, int v, const Vec3& x) const { s.pos[v] = in_plane(x); }

// Each node keeps its own height over the plane (z, or along the frame's
// normal), within kPlaneTolerance of it.
Vec3 PlaneGeometry::position(const MeshState& s, int v) const {
  if (!ref_.frame) return {s.pos[v].x(), s.pos[v].y(), ref_.mesh.nodes[v].z()};
  const PlaneFrame& f = *ref_.frame;
  return f.to_space(s.pos[v]) + f.n * f.n.dot(ref_.position(v) - f.origin);
}

Vec2 PlaneGeometry::to_curve_plane(const Vec3& x) const { return in_plane(x); }

double PlaneGeometry::quality(const MeshState& s, int f) const {
  const Triangle& t = ref_.mesh.triangles[f];
  return mean_ratio(s.pos[t[0]], s.pos[t[1]], s.pos[t[2]]);
}

bool PlaneGeometry::inverted(const MeshState& s, int f) const {
  const Triangle& t = ref_.mesh.triangles[f];
  const Vec2 e1 = s.pos[t[1]] - s.pos[t[0]], e2 = s.pos[t[2]] - s.pos[t[0]];
  return e1.x() * e2.y() - e1.y() * e2.x() <= 0.0;
}

void PlaneGeometry::check_curves(const std::vector<Curve>& curves) const {
  for (const Curve& c : curves) {
    for (int seg = 0; seg < c.num_segments(); ++seg) {
      for (int k = 0; k < 8; ++k) {  // samples enough to catch a curve leaving the mesh
        const Vec2 p = c.segments[seg].eval(k / 8.0);
        if (ref_.locator.locate(ref_.mesh, p) >= 0) continue;
        if (ref_.boundary.nearest(p).distance <= boundary_snap_ * element_size_at(ref_, p))
          continue;  // on the wall, within the snap distance
        std::ostringstream m;
        m << "curve '" << c.id << "' leaves the mesh near (" << p.x() << ", " << p.y()
          << "), on its segment " << seg << " (from point " << seg << ")";
        throw CurveError(m.str());
      }
    }
  }
}

double PlaneGeometry::move_tolerance(const AlignOptions& o) const { return o.tolerance; }

std::vector<CurveSpec> curves_in_plane(const ReferenceMesh& ref, std::vector<CurveSpec> specs) {
  if (!ref.frame) return specs;
  const PlaneFrame& m = *ref.frame;
  for (CurveSpec& c : specs) {
    const PlaneFrame p = frame_of(c.plane);
    const double facing = m.n.dot(p.n);
    if (!(std::abs(facing) > 1e-3))
      throw CurveError("curve '" + c.id +
                       "': its plane is perpendicular to the plane the mesh lies in, so its "
                       "points have no place on the mesh");
    for (Vec2& q : c.points) {
      const Vec3 x = p.to_space(q);
      q = m.to_plane(x + p.n * (m.n.dot(m.origin - x) / facing));
    }
    c.plane = CurvePlane{};
  }
  return specs;
}

}  // namespace ralign
