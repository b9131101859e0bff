#include "global/relaxed_reference.hpp"

#include "curves/segment_index.hpp"
#include "geometry/geometry.hpp"
#include "global/global_smoothing.hpp"
#include "state/mesh_state.hpp"
#include "sweep/problem.hpp"

namespace ralign {

bool relaxes(const ReferenceMesh& ref, const AlignOptions& options) {
  return options.relax_reference && ref.planar && options.target == Target::Ideal;
}

std::optional<Mesh> relaxed_mesh(const ReferenceMesh& ref, const AlignOptions& options) {
  if (!relaxes(ref, options)) return std::nullopt;
  const std::unique_ptr<Geometry> geometry =
      make_geometry(ref, CurvePlane{}, options.tuning, options.target);
  const std::vector<Curve> none;
  const SegmentIndex index(none);
  const AlignmentState start = reference_state(ref, options);
  const Problem p(ref, options, *geometry, none, index, start);
  MeshState s = mesh_state_from(start);
  geometry->load(s, start.positions);
  const GlobalPhase g = smooth_globally(p, s, -1, {});
  Mesh out = ref.in_space();
  if (!g.smoothed()) return out;
  for (int v = 0; v < s.num_nodes(); ++v) out.nodes[v] = geometry->position(s, v);
  return out;
}

}  // namespace ralign
