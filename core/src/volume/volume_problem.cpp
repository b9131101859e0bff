#include "volume/volume_problem.hpp"

namespace ralign {

VolumeProblem::VolumeProblem(const TetReference& r, const AlignOptions& o,
                             const std::vector<SmoothSurface>& ss)
    : ref(r), options(o), surfaces(ss) {
  const int nv = r.num_nodes();
  in_band.assign(nv, 0);
  sides.resize(nv);
  for (int k = 0; k < static_cast<int>(ss.size()); ++k) {
    const SmoothSurface& s = ss[k];
    for (int v = 0; v < nv; ++v) {
      if (r.topo.nt_offset[v] == r.topo.nt_offset[v + 1]) continue;  // in no tetrahedron
      const Vec3& x = r.mesh.nodes[v];
      const double reach = 2.0 * r.reach[v];
      if (s.bbox().squared_distance(x) > reach * reach) continue;
      const SurfaceHit h = s.closest_within(x, reach);
      if (h.face < 0) continue;
      sides[v].push_back({k, s.signed_distance(x, h)});
      in_band[v] = 1;
    }
  }
  for (int v = 0; v < nv; ++v)
    if (in_band[v]) band.push_back(v);
}

}  // namespace ralign
