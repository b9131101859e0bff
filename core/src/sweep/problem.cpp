#include "sweep/problem.hpp"

#include <limits>

namespace ralign {

Problem::Problem(const ReferenceMesh& ref, const AlignOptions& options, const Geometry& geometry,
                 const std::vector<Curve>& curves, const SegmentIndex& index,
                 const AlignmentState& start)
    : ref(ref),
      options(options),
      geometry(geometry),
      curves(curves),
      index(index),
      start(start),
      move_tolerance(geometry.move_tolerance(options)) {
  for (int v = 0; v < ref.num_nodes(); ++v)
    if (is_curve_role(start.role[v])) start_curve_nodes.push_back(v);
}

std::vector<int> curve_node_candidates(const Problem& p, const MeshState& s) {
  std::vector<int> out = p.start_curve_nodes;
  for (int v : s.touched_nodes)
    if (!is_curve_role(p.start.role[v])) out.push_back(v);  // else listed already
  return out;
}

double curve_key_of(const MeshState& s, int v, int c) {
  if (s.on_curve(v) && s.place[v].curve == c) return curve_key(s.place[v]);
  for (const auto& [w, pl] : s.extra_places)
    if (w == v && pl.curve == c) return curve_key(pl);
  return std::numeric_limits<double>::quiet_NaN();
}

Box2 local_box(const Problem& p, const MeshState& s, int v) {
  Box2 box;
  box.extend(s.pos[v]);
  for (const int* w = p.topo().neighbours_begin(v); w != p.topo().neighbours_end(v); ++w)
    box.extend(s.pos[*w]);
  return box;
}

}  // namespace ralign
