#include "volume/surface_projection.hpp"

#include <optional>

namespace ralign {

namespace {

// Where v's edges to the other side of surface k cross it: v moved there
// shrinks the tetrahedra of that edge along it, so such a place is often
// admissible where the nearest point is not.
std::vector<OnSurface> edge_crossings(const VolumeProblem& p, const VolumeState& s, int v, int k) {
  std::vector<OnSurface> out;
  const SmoothSurface& surface = p.surfaces[k];
  const bool inside = s.memo.distance(surface, v, k, s.x[v]) < 0;
  for (const int* w = p.ref.topo.neighbours_begin(v); w != p.ref.topo.neighbours_end(v); ++w) {
    if (s.keep[k][*w] != (inside ? 1 : -1)) continue;  // a neighbour kept on the other side
    const std::optional<SegmentCrossing> c = surface.intersect_segment(s.x[v], s.x[*w]);
    if (c) out.push_back({c->hit.face, c->hit.u, c->hit.v, c->hit.point});
  }
  return out;
}

}  // namespace

bool would_flatten(const VolumeProblem& p, const VolumeState& s, int v, int k) {
  for (const int* t = p.ref.topo.tets_begin(v); t != p.ref.topo.tets_end(v); ++t) {
    int on = 0;
    for (int w : p.ref.mesh.tets[*t]) on += w != v && s.on_surface(w) && s.place[w].surface == k;
    if (on == 3) return true;
  }
  return false;
}

Projection project_onto_surface(const VolumeProblem& p, const VolumeState& s, int v, int k,
                                double epsilon, double reach, bool flattens, TetLocalMesh& star) {
  Projection out;
  if (flattens && would_flatten(p, s, v, k)) return out;
  const SmoothSurface& surface = p.surfaces[k];
  const SurfaceHit h = surface.closest(s.x[v], s.memo.face(v, k));
  if (!(h.distance <= reach)) return out;
  star_of(p, s, v, star);
  const MoveSettings settings = volume_move_settings(p);
  // From the nearest point and from where v's crossing edges cross the
  // surface: each point and the objective's best place from it, whichever
  // is admissible and best.
  std::vector<OnSurface> starts{{h.face, h.u, h.v, h.point}};
  for (const OnSurface& c : edge_crossings(p, s, v, k)) starts.push_back(c);
  std::vector<OnSurface> tries;
  for (const OnSurface& a : starts) {
    tries.push_back(a);
    tries.push_back(move_on_surface(p, star, k, a, settings));
  }
  for (const OnSurface& c : tries) {
    const double a = admissibility(star, c.x, epsilon);
    if (!(a > 1) || !keeps_sides(p, s, v, c.x, k)) continue;
    if (out.found && !(objective_value(star, c.x, settings.n, 0) <
                       objective_value(star, out.at.x, settings.n, 0)))
      continue;
    out = {true, c, a};
  }
  return out;
}

void place_on_surface(VolumeState& s, int v, int k, const OnSurface& at, NodeRole role) {
  s.touch(v);
  s.x[v] = at.x;
  s.role[v] = role;
  SurfacePlace& place = s.place[v];
  place = SurfacePlace{};
  place.surface = k;
  place.face = at.face, place.u = at.u, place.v = at.v;
}

}  // namespace ralign
