#include "output_fields.hpp"

#include "ralign/quality.hpp"

namespace ralign::cli {

Mesh mesh_at(const Mesh& reference, const AlignmentState& state) {
  Mesh m = reference;
  m.nodes = state.positions;
  return m;
}

std::vector<int> on_curve_index(const AlignmentState& state) {
  std::vector<int> curve(state.role.size(), -1);
  for (size_t v = 0; v < state.role.size(); ++v) {
    if (is_curve_role(state.role[v])) curve[v] = state.place[v].curve;
  }
  return curve;
}

io::MeshFields output_fields(const Mesh& reference, const AlignmentState& state) {
  const size_t nv = reference.nodes.size();
  std::vector<double> on_curve(nv), role(nv), dx(nv), dy(nv), dz(nv);
  const std::vector<int> curve = on_curve_index(state);
  for (size_t v = 0; v < nv; ++v) {
    on_curve[v] = curve[v];
    role[v] = static_cast<double>(state.role[v]);
    dx[v] = state.positions[v].x() - reference.nodes[v].x();
    dy[v] = state.positions[v].y() - reference.nodes[v].y();
    dz[v] = state.positions[v].z() - reference.nodes[v].z();
  }
  io::MeshFields f;
  f.point_data = {{"on_curve", std::move(on_curve)},
                  {"role", std::move(role)},
                  {"displacement_x", std::move(dx)},
                  {"displacement_y", std::move(dy)},
                  {"displacement_z", std::move(dz)}};
  // The state's own qualities describe its positions (alignment_state.hpp).
  const bool measured =
      state.has_quality && state.triangle_quality.size() == reference.triangles.size();
  f.cell_data = {{"quality", measured ? state.triangle_quality
                                      : mesh_qualities(mesh_at(reference, state), reference)}};
  return f;
}

}  // namespace ralign::cli
