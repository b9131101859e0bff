#include "geometry/surface_geometry.hpp"

#include <sstream>

#include "ralign/errors.hpp"
#include "ralign/quality.hpp"

namespace ralign {
namespace {

// The metric L of section 4.4 for a triangle with unit normal n seen in
// the frame: plane coordinates -> coordinates in the triangle's own plane
// (inverse of the projection along the frame's normal).
Mat2 triangle_metric(const PlaneFrame& f, const Vec3& n) {
  Vec3 t1 = f.e1 - f.e1.dot(n) * n;
  if (t1.norm() < 1e-12) t1 = f.e2 - f.e2.dot(n) * n;
  t1.normalize();
  const Vec3 t2 = n.cross(t1);
  Mat2 M;  // triangle plane (t1, t2) -> frame plane (e1, e2)
  M << t1.dot(f.e1), t2.dot(f.e1), t1.dot(f.e2), t2.dot(f.e2);
  if (!(M.determinant() > 1e-6)) return Mat2::Identity();
  return M.inverse();
}

Vec3 oriented_normal(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& ref_n) {
  const Vec3 n = (a - p).cross(b - p);
  return n.norm() > 0 && n.dot(ref_n) > 0 ? Vec3(n.normalized()) : ref_n;
}

}  // namespace

SurfaceGeometry::SurfaceGeometry(const ReferenceMesh& ref, const PlaneFrame& curve_plane,
                                 const Tuning& tuning)
    : ref_(ref), surface_(ref.mesh, ref.topo, curve_plane), facing_cosine_(tuning.facing_cosine) {}

Chart SurfaceGeometry::chart_of(const MeshState& s, int v) const {
  const Vec3& n = surface_.plane().n;
  for (const int* f = ref_.topo.triangles_begin(v); f != ref_.topo.triangles_end(v); ++f) {
    const Triangle& t = ref_.mesh.triangles[*f];
    const Vec3 c = (s.pos3[t[1]] - s.pos3[t[0]]).cross(s.pos3[t[2]] - s.pos3[t[0]]);
    // A steep star is optimised on its own plane (the paper's ref. [1]).
    if (c.dot(n) <= facing_cosine_ * c.norm())
      return {false, PlaneFrame::at(s.pos3[v], star_normal(s, v))};
  }
  return {};
}

Vec2 SurfaceGeometry::local_mesh(const MeshState& s, int v, const Chart& c, LocalMesh& out) const {
  const PlaneFrame& frame = c.curve_plane ? surface_.plane() : c.frame;
  out.clear();
  const Topology& topo = ref_.topo;
  for (const int* f = topo.triangles_begin(v); f != topo.triangles_end(v); ++f) {
    const Triangle& t = ref_.mesh.triangles[*f];
    const int k = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    const int a = t[(k + 1) % 3], b = t[(k + 2) % 3];
    out.a.push_back(frame.to_plane(s.pos3[a]));
    out.b.push_back(frame.to_plane(s.pos3[b]));
    const Vec3 n = oriented_normal(s.pos3[v], s.pos3[a], s.pos3[b], surface_.normal(*f));
    out.add_metric(triangle_metric(frame, n));
    if (target == Target::Reference) add_reference_target(ref_, *f, v, out);
  }
  // A tangent frame has its origin at the node.
  return c.curve_plane ? s.pos[v] : Vec2::Zero();
}

bool SurfaceGeometry::place(MeshState& s, int v, const Chart& c, const Vec2& x) const {
  SurfacePoint p;
  if (c.curve_plane) {
    if (surface_.lift(x, p) != 1) return false;
    s.touch(v);
    s.pos[v] = x;
  } else {
    p = surface_.closest(c.frame.to_space(x), s.face[v]);
    s.touch(v);
    s.pos[v] = surface_.plane().to_plane(p.x);
  }
  s.pos3[v] = p.x;
  s.face[v] = p.face;
  return true;
}

void SurfaceGeometry::put(MeshState& s, int v, const Vec3& x) const {
  s.touch(v);
  s.pos3[v] = x;
  s.face[v] = surface_.face_of_node(v);
  s.pos[v] = surface_.plane().to_plane(x);
}

void SurfaceGeometry::load(MeshState& s, const std::vector<Vec3>& positions) const {
  const int nv = static_cast<int>(positions.size());
  s.pos3 = positions;
  s.face.resize(nv);
  s.pos.resize(nv);
  for (int v = 0; v < nv; ++v) {
    s.face[v] = surface_.face_of_node(v);
    s.pos[v] = surface_.plane().to_plane(s.pos3[v]);
  }
}

void SurfaceGeometry::load_node(MeshState& s, int v, const Vec3& x) const {
  s.pos3[v] = x;
  s.face[v] = surface_.face_of_node(v);
  s.pos[v] = surface_.plane().to_plane(x);
}

Vec3 SurfaceGeometry::position(const MeshState& s, int v) const { return s.pos3[v]; }

Vec2 SurfaceGeometry::to_curve_plane(const Vec3& x) const { return surface_.plane().to_plane(x); }

double SurfaceGeometry::quality(const MeshState& s, int f) const {
  const Triangle& t = ref_.mesh.triangles[f];
  const Vec3 &a = s.pos3[t[0]], &b = s.pos3[t[1]], &c = s.pos3[t[2]];
  const double sign = (b - a).cross(c - a).dot(surface_.normal(f)) > 0 ? 1 : -1;
  return sign * mean_ratio(a, b, c);
}

bool SurfaceGeometry::inverted(const MeshState& s, int f) const {
  const Triangle& t = ref_.mesh.triangles[f];  // judged against the reference normal
  const Vec3 c = (s.pos3[t[1]] - s.pos3[t[0]]).cross(s.pos3[t[2]] - s.pos3[t[0]]);
  return c.dot(surface_.normal(f)) <= 0.0;
}

void SurfaceGeometry::check_curves(const std::vector<Curve>& curves) const {
  for (const Curve& c : curves) {
    for (int seg = 0; seg < c.num_segments(); ++seg) {
      for (int k = 0; k < 8; ++k) {
        const Vec2 p = c.segments[seg].eval(k / 8.0);
        SurfacePoint hit;
        const int hits = surface_.lift(p, hit);
        if (hits == 1) continue;
        std::ostringstream m;
        m << "curve '" << c.id << "' near (" << p.x() << ", " << p.y() << ") of its plane, segment "
          << seg << ": "
          << (hits == 0 ? "leaves the surface (nothing to lift onto along the plane's normal)"
                        : "the surface folds over the plane there (the lift is ambiguous)");
        throw CurveError(m.str());
      }
    }
  }
}

double SurfaceGeometry::move_tolerance(const AlignOptions& o) const { return o.surface_tolerance; }

Vec3 SurfaceGeometry::star_normal(const MeshState& s, int v) const {
  Vec3 n = Vec3::Zero();
  for (const int* f = ref_.topo.triangles_begin(v); f != ref_.topo.triangles_end(v); ++f) {
    const Triangle& t = ref_.mesh.triangles[*f];
    const Vec3 c = (s.pos3[t[1]] - s.pos3[t[0]]).cross(s.pos3[t[2]] - s.pos3[t[0]]);
    n += c.dot(surface_.normal(*f)) > 0 ? c : Vec3(surface_.normal(*f));
  }
  return n.normalized();
}

}  // namespace ralign
