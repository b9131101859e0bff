#include "sweep/speed_limit.hpp"

#include <algorithm>

#include "metric/objective.hpp"

namespace ralign {
namespace {

// Back along v's move, to cap from where it was (`from`), or less far where
// that would leave a triangle inadmissible or worse than `floor`.
void pull_back(const Problem& p, MeshState& s, int v, const Vec2& from, double cap, double floor,
               LocalMesh& local) {
  const Vec2 x = s.pos[v];
  p.geometry.local_mesh(s, v, local);
  const double worst = std::min(floor, min_quality(local, x));
  const Vec2 limited = from + (x - from) * (cap / (x - from).norm());
  for (double a = 1.0; a > 1.0 / 64; a *= 0.5) {  // towards x until acceptable
    const Vec2 y = x + a * (limited - x);
    if (min_sigma(local, y) > p.options.epsilon * sigma_scale(local, y) &&
        min_quality(local, y) >= worst) {
      p.geometry.place(s, v, y);
      return;
    }
  }
}

}  // namespace

void limit_free_node_speed(const Problem& p, MeshState& s, double cap, double floor) {
  if (!s.pos3.empty() || !(cap > 0)) return;
  LocalMesh local;
  for (const int v : s.touched_nodes) {  // only they moved; v is touched already
    // Free nodes only: a boundary node pulled back along its chord would
    // leave a curved wall.
    if (s.role[v] != NodeRole::Free) continue;
    const Vec2 from = p.geometry.to_curve_plane(p.start.positions[v]);
    if ((s.pos[v] - from).norm() > cap) pull_back(p, s, v, from, cap, floor, local);
  }
}

}  // namespace ralign
