#include "ralign/workspace.hpp"

#include <cmath>
#include <limits>

namespace ralign {
namespace {

double mean_edge_length(const Mesh& mesh, const Topology& topo, int v) {
  double sum = 0;
  for (const int* w = topo.neighbours_begin(v); w != topo.neighbours_end(v); ++w)
    sum += (mesh.nodes[*w] - mesh.nodes[v]).norm();
  return topo.degree(v) ? sum / topo.degree(v) : 1.0;
}

}  // namespace

void init_workspace(Workspace& ws, const Mesh& mesh, const Topology& topo,
                    const AlignOptions& options, const AlignmentState& state,
                    std::vector<Curve> curves) {
  const int nv = mesh.num_nodes();
  ws.mesh = &mesh;
  ws.topo = &topo;
  ws.options = options;
  ws.pos.resize(nv);
  for (int v = 0; v < nv; ++v) ws.pos[v] = state.positions[v].head<2>();
  ws.role = state.role;
  ws.place = state.place;
  ws.extra_places = state.extra_places;
  ws.curves = std::move(curves);
  ws.index = SegmentIndex(ws.curves);
  ws.eps_scale.assign(nv, 1.0);
  ws.hold.assign(nv, 0);
  ws.active.assign(nv, 0);
  ws.slide_dir.assign(nv, Vec2::Zero());
  ws.size.resize(nv);
  for (int v = 0; v < nv; ++v) ws.size[v] = mean_edge_length(mesh, topo, v);
}

AlignmentState to_state(const Workspace& ws) {
  AlignmentState s;
  s.positions.resize(ws.num_nodes());
  for (int v = 0; v < ws.num_nodes(); ++v)
    s.positions[v] = Vec3(ws.pos[v].x(), ws.pos[v].y(), ws.mesh->nodes[v].z());
  s.role = ws.role;
  s.place = ws.place;
  s.extra_places = ws.extra_places;
  s.curves = ws.curves;
  s.aligned = true;
  return s;
}

void gather_local(const Workspace& ws, int v, LocalMesh& out) {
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

void activate_around(Workspace& ws, int v) {
  ws.active[v] = 1;
  for (const int* w = ws.topo->neighbours_begin(v); w != ws.topo->neighbours_end(v); ++w)
    ws.active[*w] = 1;
}

}  // namespace ralign
