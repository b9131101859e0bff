#include "state/reference_mesh.hpp"

#include <cmath>

#include "mesh/feature_nodes.hpp"
#include "mesh/plane_frame.hpp"
#include "ralign/errors.hpp"

namespace ralign {
namespace {

Mesh checked(Mesh mesh) {
  const auto issues = check_mesh(mesh, 1);
  if (!issues.empty()) throw MeshError(issues.front().message);
  orient_consistently(mesh);
  return mesh;
}

// In z = 0 or in another plane z = c (within kPlaneTolerance): the same
// plane mesh wherever it is written, each node keeping its z.
bool in_horizontal_plane(const Mesh& mesh) {
  if (is_planar(mesh)) return true;
  const std::optional<PlaneFrame> p = plane_of(mesh, kPlaneTolerance);
  return p && std::abs(p->n.x()) <= kPlaneTolerance && std::abs(p->n.y()) <= kPlaneTolerance;
}

std::vector<double> qualities(const Mesh& mesh, bool planar) {
  if (planar) return triangle_qualities(mesh);
  std::vector<double> q;  // a surface: each triangle in its own plane
  for (const Triangle& t : mesh.triangles)
    q.push_back(mean_ratio(mesh.nodes[t[0]], mesh.nodes[t[1]], mesh.nodes[t[2]]));
  return q;
}

}  // namespace

// The checked mesh, and for a tilted plane mesh its plane's frame, the mesh
// in that plane's coordinates and the mesh as given.
struct ReferenceMesh::Placed {
  Mesh mesh;
  std::optional<PlaneFrame> frame;
  std::optional<Mesh> space;
};

ReferenceMesh::Placed ReferenceMesh::place(Mesh mesh) {
  Placed out;
  if (!in_horizontal_plane(mesh))
    if (std::optional<PlaneFrame> f = plane_of(mesh, kPlaneTolerance)) {
      out.frame = f;
      out.space = mesh;
      for (Vec3& x : mesh.nodes) x << f->to_plane(x), 0;
    }
  out.mesh = std::move(mesh);
  return out;
}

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

ReferenceMesh::ReferenceMesh(Mesh m, const Tuning& tuning)
    : ReferenceMesh(place(checked(std::move(m))), tuning) {}

ReferenceMesh::ReferenceMesh(Placed p, const Tuning& tuning)
    : mesh(std::move(p.mesh)),
      frame(p.frame),
      space(std::move(p.space)),
      topo(build_topology(mesh)),
      node_size(node_sizes(mesh, topo)),
      boundary(mesh, topo, tuning.boundary_corner_angle),
      planar(frame || in_horizontal_plane(mesh)),
      locator(mesh) {
  triangle_quality = qualities(mesh, planar);
  quality = summarize_quality(triangle_quality);
  inverted = planar ? count_inverted(mesh) : 0;
}

NodeRole rest_role(const ReferenceMesh& ref, const AlignOptions& options, int v) {
  // A node in no triangle has no local mesh to judge a move by: it stays
  // where it is (check_mesh, mesh.hpp), on a plane and on a surface alike.
  if (ref.topo.triangles_begin(v) == ref.topo.triangles_end(v)) return NodeRole::Fixed;
  if (!ref.topo.is_boundary_node[v]) return NodeRole::Free;
  const bool slides = ref.planar && options.slide_boundary && !ref.boundary.is_corner(v);
  return slides ? NodeRole::OnBoundary : NodeRole::Fixed;
}

AlignmentState reference_state(const ReferenceMesh& ref, const AlignOptions& options) {
  AlignmentState s;
  s.positions = ref.in_space().nodes;
  s.quality = ref.quality;
  s.triangle_quality = ref.triangle_quality;
  s.has_quality = true;
  const int nv = ref.num_nodes();
  s.role.assign(nv, NodeRole::Free);
  s.place.assign(nv, {});
  if (!ref.planar) {
    const std::vector<char> feature = feature_nodes(ref.mesh, ref.topo, options.feature_angle);
    for (int v = 0; v < nv; ++v)
      if (feature[v] || ref.topo.is_boundary_node[v] ||
          rest_role(ref, options, v) == NodeRole::Fixed)
        s.role[v] = NodeRole::Fixed;
    return s;
  }
  for (int v = 0; v < nv; ++v) s.role[v] = rest_role(ref, options, v);
  return s;
}

}  // namespace ralign
