#include "ralign/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ralign {
std::vector<double> node_sizes(const Mesh& mesh, const Topology& topo) {
  std::vector<double> size(mesh.num_nodes(), 1.0);
  for (int v = 0; v < mesh.num_nodes(); ++v) {
    double sum = 0;
    for (const int* w = topo.neighbours_begin(v); w != topo.neighbours_end(v); ++w)
      sum += (mesh.nodes[*w] - mesh.nodes[v]).norm();
    if (topo.degree(v)) size[v] = sum / topo.degree(v);
  }
  return size;
}

void init_workspace(Workspace& ws, const Mesh& mesh, const Topology& topo,
                    const std::vector<double>& node_size, const AlignOptions& options,
                    const AlignmentState& state, std::vector<Curve> curves) {
  const int nv = mesh.num_nodes();
  ws.mesh = &mesh;
  ws.topo = &topo;
  ws.options = options;
  ws.pos.resize(nv);
  for (int v = 0; v < nv; ++v) ws.pos[v] = state.positions[v].head<2>();
  ws.surface = false;
  ws.ref_surface = nullptr;
  ws.pos3.clear();
  ws.face.clear();
  ws.role = state.role;
  ws.place = state.place;
  ws.extra_places = state.extra_places;
  ws.curves = std::move(curves);
  ws.index = SegmentIndex(ws.curves);
  ws.eps_scale.assign(nv, 1.0);
  ws.hold.assign(nv, 0);
  ws.active.assign(nv, 0);
  ws.active_nodes.clear();
  ws.touched.assign(nv, 0);
  ws.touched_nodes.clear();
  ws.start_curve_nodes.clear();
  for (int v = 0; v < nv; ++v)
    if (ws.on_curve(v)) ws.start_curve_nodes.push_back(v);
  ws.start = &state;
  ws.slide_dir.assign(nv, Vec2::Zero());
  ws.size = node_size.data();
}

AlignmentState to_state(Workspace&& ws) {
  AlignmentState s;
  s.positions.resize(ws.num_nodes());
  for (int v = 0; v < ws.num_nodes(); ++v)
    s.positions[v] =
        ws.surface ? ws.pos3[v] : Vec3(ws.pos[v].x(), ws.pos[v].y(), ws.mesh->nodes[v].z());
  s.role = std::move(ws.role);
  s.place = std::move(ws.place);
  s.extra_places = std::move(ws.extra_places);
  s.curves = std::move(ws.curves);
  s.aligned = true;
  return s;
}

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

void gather_local_in(const Workspace& ws, int v, const PlaneFrame& frame, LocalMesh& out) {
  out.clear();
  const Topology& topo = *ws.topo;
  for (const int* f = topo.triangles_begin(v); f != topo.triangles_end(v); ++f) {
    const Triangle& t = ws.mesh->triangles[*f];
    const int k = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    const int a = t[(k + 1) % 3], b = t[(k + 2) % 3];
    out.a.push_back(frame.to_plane(ws.pos3[a]));
    out.b.push_back(frame.to_plane(ws.pos3[b]));
    const Vec3 n = oriented_normal(ws.pos3[v], ws.pos3[a], ws.pos3[b], ws.ref_surface->normal(*f));
    out.add_metric(triangle_metric(frame, n));
  }
}

Vec3 star_normal(const Workspace& ws, int v) {
  Vec3 n = Vec3::Zero();
  for (const int* f = ws.topo->triangles_begin(v); f != ws.topo->triangles_end(v); ++f) {
    const Triangle& t = ws.mesh->triangles[*f];
    const Vec3 c = (ws.pos3[t[1]] - ws.pos3[t[0]]).cross(ws.pos3[t[2]] - ws.pos3[t[0]]);
    n += c.dot(ws.ref_surface->normal(*f)) > 0 ? c : Vec3(ws.ref_surface->normal(*f));
  }
  return n.normalized();
}

bool over_plane(const Workspace& ws, int v) {
  if (!ws.surface) return true;
  const Vec3& n = ws.ref_surface->plane().n;
  for (const int* f = ws.topo->triangles_begin(v); f != ws.topo->triangles_end(v); ++f) {
    const Triangle& t = ws.mesh->triangles[*f];
    const Vec3 c = (ws.pos3[t[1]] - ws.pos3[t[0]]).cross(ws.pos3[t[2]] - ws.pos3[t[0]]);
    if (c.dot(n) <= 0.25 * c.norm()) return false;  // steeper than ~75 degrees
  }
  return true;
}

void mark_touched(Workspace& ws, int v) {
  if (ws.touched[v]) return;
  ws.touched[v] = 1;
  ws.touched_nodes.push_back(v);
}

std::vector<int> curve_node_candidates(const Workspace& ws) {
  std::vector<int> out = ws.start_curve_nodes;
  for (int v : ws.touched_nodes)
    if (!is_curve_role(ws.start->role[v])) out.push_back(v);  // else listed already
  return out;
}

bool move_node(Workspace& ws, int v, const Vec2& x) {
  if (!ws.surface) {
    mark_touched(ws, v);
    ws.pos[v] = x;
    return true;
  }
  SurfacePoint p;
  if (ws.ref_surface->lift(x, p) != 1) return false;
  mark_touched(ws, v);
  ws.pos[v] = x;
  ws.pos3[v] = p.x;
  ws.face[v] = p.face;
  return true;
}

void reset_node(Workspace& ws, int v) {
  mark_touched(ws, v);
  if (ws.surface) {
    ws.pos3[v] = ws.mesh->nodes[v];
    ws.face[v] = ws.ref_surface->face_of_node(v);
    ws.pos[v] = ws.ref_surface->plane().to_plane(ws.pos3[v]);
  } else {
    ws.pos[v] = ws.mesh->nodes[v].head<2>();
  }
}

void revert_node(Workspace& ws, int v) {
  const AlignmentState& s = *ws.start;
  if (ws.surface) {  // as solve_from sets a surface run up
    ws.pos3[v] = s.positions[v];
    ws.face[v] = ws.ref_surface->face_of_node(v);
    ws.pos[v] = ws.ref_surface->plane().to_plane(ws.pos3[v]);
  } else {
    ws.pos[v] = s.positions[v].head<2>();
  }
  ws.role[v] = s.role[v];
  ws.place[v] = s.place[v];
}

void gather_local(const Workspace& ws, int v, LocalMesh& out) {
  if (ws.surface) {
    gather_local_in(ws, v, ws.ref_surface->plane(), out);
    return;
  }
  out.clear();
  const Topology& topo = *ws.topo;
  for (const int* f = topo.triangles_begin(v); f != topo.triangles_end(v); ++f) {
    const Triangle& t = ws.mesh->triangles[*f];
    const int k = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    out.a.push_back(ws.pos[t[(k + 1) % 3]]);
    out.b.push_back(ws.pos[t[(k + 2) % 3]]);
  }
}

Box2 local_box(const Workspace& ws, int v) {
  Box2 box;
  box.extend(ws.pos[v]);
  for (const int* w = ws.topo->neighbours_begin(v); w != ws.topo->neighbours_end(v); ++w)
    box.extend(ws.pos[*w]);
  return box;
}

double curve_key_of(const Workspace& ws, int v, int c) {
  if (ws.on_curve(v) && ws.place[v].curve == c) return curve_key(ws.place[v]);
  for (const auto& [w, p] : ws.extra_places)
    if (w == v && p.curve == c) return curve_key(p);
  return std::numeric_limits<double>::quiet_NaN();
}

namespace {

void activate(Workspace& ws, int v) {
  if (ws.active[v]) return;
  ws.active[v] = 1;
  ws.active_nodes.push_back(v);
}

}  // namespace

void activate_around(Workspace& ws, int v) {
  activate(ws, v);
  for (const int* w = ws.topo->neighbours_begin(v); w != ws.topo->neighbours_end(v); ++w)
    activate(ws, *w);
}

void activate_all(Workspace& ws) {
  for (int v = 0; v < ws.num_nodes(); ++v) activate(ws, v);
}

}  // namespace ralign
