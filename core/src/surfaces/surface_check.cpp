#include "surfaces/surface_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "mesh/topology.hpp"
#include "ralign/errors.hpp"
#include "surfaces/surface_edges.hpp"

namespace ralign {
namespace {

[[noreturn]] void fail(const SurfaceSpec& spec, const std::string& what) {
  throw MeshError("surface '" + spec.id + "': " + what);
}

// A vertex whose triangles form two or more fans (a bowtie): the surface is
// not a manifold there.
void check_fans(const SurfaceSpec& spec, const SurfaceEdges& edges) {
  const Mesh& m = spec.triangulation;
  const std::vector<int> fan = corner_groups(m, edges, [](int, int) { return true; });
  for (int v = 0; v < m.num_nodes(); ++v) {
    int first = -1, count = 0;
    std::vector<int> seen;
    for (int i = edges.vf_offset[v]; i < edges.vf_offset[v + 1]; ++i) {
      const int f = edges.vf_index[i];
      const Triangle& t = m.triangles[f];
      const int c = 3 * f + (t[0] == v ? 0 : t[1] == v ? 1 : 2);
      if (std::find(seen.begin(), seen.end(), fan[c]) != seen.end()) continue;
      seen.push_back(fan[c]);
      if (first < 0) first = f;
      ++count;
    }
    if (count <= 1) continue;
    std::ostringstream s;
    s << "vertex " << v << " is non-manifold: its triangles form " << count
      << " fans that meet only at it (triangle " << first << " is in the first)";
    fail(spec, s.str());
  }
}

void check_options(const SurfaceSpec& spec) {
  if (!(spec.feature_angle >= 0.0 && spec.feature_angle <= 180.0)) {
    std::ostringstream s;
    s << "feature angle " << spec.feature_angle << " is not in [0, 180] degrees";
    fail(spec, s.str());
  }
  const Mesh& m = spec.triangulation;
  const Topology topo = build_topology(m);
  for (const auto& e : spec.feature_edges) {
    const bool in_range = e[0] >= 0 && e[0] < m.num_nodes() && e[1] >= 0 && e[1] < m.num_nodes();
    if (in_range && e[0] != e[1] && topo.has_edge(e[0], e[1])) continue;
    fail(spec, "feature edge (" + std::to_string(e[0]) + ", " + std::to_string(e[1]) +
                   ") is not an edge of the triangulation");
  }
  for (int v : spec.prescribed) {
    if (v >= 0 && v < m.num_nodes() && topo.vt_offset[v] < topo.vt_offset[v + 1]) continue;
    fail(spec, "prescribed vertex " + std::to_string(v) + " is not a vertex of a triangle");
  }
}

}  // namespace

void check_surface(const SurfaceSpec& spec) {
  const std::vector<MeshIssue> issues = check_mesh(spec.triangulation, 1);
  if (!issues.empty()) fail(spec, issues.front().message);
  check_fans(spec, build_surface_edges(spec.triangulation));
  check_options(spec);
}

}  // namespace ralign
