#include "volume/star.hpp"

#include <cmath>

#include "mesh/tet_faces.hpp"

namespace ralign {

void star_of(const VolumeProblem& p, const VolumeState& s, int v, TetLocalMesh& out) {
  out.clear();
  const bool targets = p.options.target == Target::Reference;
  const std::vector<Vec3>& ref = p.ref.mesh.nodes;
  for (const int* t = p.ref.topo.tets_begin(v); t != p.ref.topo.tets_end(v); ++t) {
    const Tet& tet = p.ref.mesh.tets[*t];
    int k = 0;
    while (tet[k] != v) ++k;
    // The face opposite v, its normal out of the tetrahedron: (v, a, b, c)
    // is then positively oriented.
    const int a = tet[kTetFace[k][0]], b = tet[kTetFace[k][1]], c = tet[kTetFace[k][2]];
    out.add(s.x[a], s.x[b], s.x[c]);
    if (targets) out.add_target(ref[a] - ref[v], ref[b] - ref[v], ref[c] - ref[v]);
  }
}

double admissibility(const TetLocalMesh& star, const Vec3& x, double epsilon) {
  const double scale = sigma_scale(star, x);
  if (!(scale > 0)) return 0;
  return min_sigma(star, x) / (std::pow(epsilon, 1.5) * scale);
}

}  // namespace ralign
