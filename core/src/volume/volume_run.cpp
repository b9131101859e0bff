#include "volume/volume_run.hpp"

#include <algorithm>
#include <cmath>

#include "metric/tet_quality.hpp"
#include "volume/interface_choice.hpp"
#include "volume/surface_projection.hpp"

namespace ralign {
namespace {

// The band's nodes to visit in the next smoothing sweep.
struct Active {
  std::vector<char> flag;
  std::vector<int> list;
  void add(int v) {
    if (flag[v]) return;
    flag[v] = 1;
    list.push_back(v);
  }
  void add_star(const VolumeProblem& p, int v) {
    add(v);
    for (const int* w = p.ref.topo.neighbours_begin(v); w != p.ref.topo.neighbours_end(v); ++w)
      if (p.in_band[*w]) add(*w);
  }
  std::vector<int> take() {
    std::vector<int> out;
    out.swap(list);
    for (int v : out) flag[v] = 0;
    std::sort(out.begin(), out.end());
    return out;
  }
};

signed char reference_side(const VolumeProblem& p, int v, int k) {
  for (const NodeSide& side : p.sides[v])
    if (side.surface == k) return side.distance < 0 ? -1 : 1;
  return 1;
}

double reference_distance(const VolumeProblem& p, int v, int k) {
  for (const NodeSide& side : p.sides[v])
    if (side.surface == k) return std::abs(side.distance);
  return INFINITY;
}

// The surface all four nodes of tetrahedron t are on (not by a forced
// projection), or -1.
int flat_on(const VolumeProblem& p, const VolumeState& s, int t) {
  const Tet& q = p.ref.mesh.tets[t];
  const int k = s.on_surface(q[0]) ? s.place[q[0]].surface : -1;
  for (int v : q)
    if (s.role[v] != NodeRole::OnCurve || s.place[v].surface != k) return -1;
  return k;
}

// The nodes chosen for a surface and not on it yet, nearest to it (for
// their size) first, each with its surface.
std::vector<std::pair<int, int>> pending(const VolumeProblem& p, const VolumeState& s) {
  std::vector<std::pair<double, std::pair<int, int>>> ranked;
  for (int v : p.band)
    for (const NodeSide& side : p.sides[v])
      if (s.keep[side.surface][v] == 0 && s.role[v] == NodeRole::Free)
        ranked.push_back({std::abs(side.distance) / p.size(v), {v, side.surface}});
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::pair<int, int>> out;
  for (const auto& [d, vk] : ranked) out.push_back(vk);
  return out;
}

// Projects what it can of the pending nodes with epsilon times `scale`.
int project_pass(const VolumeProblem& p, VolumeState& s, double scale, bool flat_ok, Active& active,
                 TetLocalMesh& star) {
  int projected = 0;
  const double epsilon = p.options.epsilon * scale;
  for (const auto& [v, k] : pending(p, s)) {
    const Projection pr = project_onto_surface(p, s, v, k, epsilon, p.ref.reach[v], !flat_ok, star);
    if (!pr.found) continue;
    place_on_surface(s, v, k, pr.at, NodeRole::OnCurve);
    ++projected;
    active.add_star(p, v);
  }
  return projected;
}

// A node kept on one side of a surface but on the other: moved back to its
// side, a fifth of its size off the surface, its neighbours woken to
// untangle what that takes.
int restore_sides(const VolumeProblem& p, VolumeState& s, Active& active) {
  int restored = 0;
  for (int v : p.band) {
    if (s.role[v] != NodeRole::Free) continue;
    for (const NodeSide& side : p.sides[v]) {
      const int k = side.surface;
      const signed char keep = s.keep[k][v];
      if (keep != -1 && keep != 1) continue;
      const SmoothSurface& surface = p.surfaces[k];
      if ((s.memo.distance(surface, v, k, s.x[v]) < 0 ? -1 : 1) == keep) continue;
      const SurfaceHit h = surface.closest(s.x[v], s.memo.face(v, k));
      s.touch(v);
      s.x[v] = h.point + keep * 0.2 * p.size(v) * surface.normal(h.face, h.u, h.v);
      ++restored;
      active.add_star(p, v);
    }
  }
  return restored;
}

// A pending node that cannot go on its surface (its place would be
// inadmissible, flat or a chord) is let go, once, and its neighbours on the
// other side go instead: the choice of nodes (interface_choice.hpp) mended
// where the mesh cannot follow it.
int swap_blocked(const VolumeProblem& p, VolumeState& s, std::vector<char>& swapped,
                 Active& active) {
  int n = 0;
  for (const auto& [v, k] : pending(p, s)) {
    if (swapped[v] || s.keep[k][v] != 0) continue;
    const signed char own = reference_side(p, v, k);
    std::vector<int> take;
    bool can = true;
    for (const int* w = p.ref.topo.neighbours_begin(v); w != p.ref.topo.neighbours_end(v); ++w) {
      if (s.keep[k][*w] != -own) continue;
      can &= s.role[*w] == NodeRole::Free && !swapped[*w];
      take.push_back(*w);
    }
    if (!can) continue;
    swapped[v] = 1;
    s.keep[k][v] = own;
    for (int w : take) s.keep[k][w] = 0;
    active.add_star(p, v);
    ++n;
  }
  return n;
}

// A tetrahedron left inverted with nodes on a surface (all four, mostly:
// a cap turned inside out): its node on the surface that moved farthest
// from its reference is let go, back to its own side, and its neighbours
// on the other side are chosen instead (swap_blocked's swap, once a node).
int release_inverted(const VolumeProblem& p, VolumeState& s, std::vector<char>& swapped,
                     Active& active) {
  int n = 0;
  for (int t = 0; t < p.ref.mesh.num_tets(); ++t) {
    const Tet& q = p.ref.mesh.tets[t];
    if (tet_sigma(s.x[q[0]], s.x[q[1]], s.x[q[2]], s.x[q[3]]) > 0) continue;
    int u = -1;
    double far = -1;
    for (int v : q) {
      if (s.role[v] != NodeRole::OnCurve || swapped[v]) continue;
      const double d = (s.x[v] - p.ref.mesh.nodes[v]).norm() / p.size(v);
      if (d > far) far = d, u = v;
    }
    if (u < 0) continue;
    const int k = s.place[u].surface;
    const signed char own = reference_side(p, u, k);
    std::vector<int> take;
    bool can = true;
    for (const int* w = p.ref.topo.neighbours_begin(u); w != p.ref.topo.neighbours_end(u); ++w) {
      if (s.keep[k][*w] != -own) continue;
      can &= s.role[*w] == NodeRole::Free;
      take.push_back(*w);
    }
    if (!can) continue;
    swapped[u] = 1;
    s.keep[k][u] = own;
    s.role[u] = NodeRole::Free;
    s.place[u] = SurfacePlace{};
    for (int w : take) s.keep[k][w] = 0;
    active.add_star(p, u);
    ++n;
  }
  return n;
}

// A tetrahedron with all four nodes on one surface (a flat cap where the
// surface bends) when one of them has no neighbour kept on the other side:
// that node need not be on the surface (the others cover its crossing
// edges), so it goes back to its own side, the farthest from the surface
// in the reference first. Returns how many went.
int let_go_flat(const VolumeProblem& p, VolumeState& s, Active& active) {
  int n = 0;
  for (int t = 0; t < p.ref.mesh.num_tets(); ++t) {
    const int k = flat_on(p, s, t);
    if (k < 0) continue;
    const Tet& q = p.ref.mesh.tets[t];
    int u = -1;
    double far = -1;
    for (int v : q) {
      if (s.place[v].curve >= 0) continue;
      const signed char own = reference_side(p, v, k);
      bool free = true;
      for (const int* w = p.ref.topo.neighbours_begin(v); w != p.ref.topo.neighbours_end(v); ++w)
        free &= s.keep[k][*w] != -own;
      const double d = reference_distance(p, v, k) / p.size(v);
      if (free && d > far) far = d, u = v;
    }
    if (u < 0) continue;
    const signed char own = reference_side(p, u, k);
    const SurfacePlace at = s.place[u];
    s.keep[k][u] = own;
    s.role[u] = NodeRole::Free;
    s.place[u] = SurfacePlace{};
    s.x[u] += own * 0.2 * p.size(u) * p.surfaces[k].normal(at.face, at.u, at.v);
    active.add_star(p, u);
    ++n;
  }
  return n;
}

constexpr int kUntangleSweeps = 12;  // sweeps after forced moves: enough for a star or two
constexpr int kRepairRounds = 6;

// One smoothing sweep of the active nodes; a node that moves more than the
// tolerance wakes its neighbours. Returns the number of such nodes.
int smooth_pass(const VolumeProblem& p, VolumeState& s, Active& active, TetLocalMesh& star) {
  int moved = 0;
  for (int v : active.take()) {
    const double d = smooth_node(p, s, v, star);
    if (!(d > p.options.tolerance * p.size(v))) continue;
    ++moved;
    active.add_star(p, v);
  }
  return moved;
}

// Sweeps until nothing moves (or kUntangleSweeps), the nodes kept on their
// sides: after forced moves, the h(sigma) objective untangles their stars.
void untangle(const VolumeProblem& p, VolumeState& s, Active& active, TetLocalMesh& star) {
  for (int k = 0; k < kUntangleSweeps && !active.list.empty(); ++k) {
    restore_sides(p, s, active);
    smooth_pass(p, s, active, star);
  }
}

// A forced projection (section 4.3): the pending nodes put on the surface's
// nearest point whatever their star, held there while the next sweeps
// untangle their neighbours.
int force_pass(const VolumeProblem& p, VolumeState& s, Active& active) {
  int forced = 0;
  for (const auto& [v, k] : pending(p, s)) {
    const SurfaceHit h = p.surfaces[k].closest(s.x[v], s.memo.face(v, k));
    place_on_surface(s, v, k, {h.face, h.u, h.v, h.point}, NodeRole::Forced);
    ++forced;
    active.add_star(p, v);
  }
  return forced;
}

void release_forced(const VolumeProblem& p, VolumeState& s, Active& active) {
  for (int v : s.touched_nodes)
    if (s.role[v] == NodeRole::Forced) {
      s.role[v] = NodeRole::OnCurve;
      active.add_star(p, v);
    }
}

// Each surface's choice of nodes (interface_choice.hpp). A node two
// surfaces chose goes to the nearer (for its size) and keeps its side of
// the other.
void choose_interfaces(const VolumeProblem& p, VolumeState& s) {
  const int ns = static_cast<int>(p.surfaces.size());
  s.keep.assign(ns, {});
  for (int k = 0; k < ns; ++k) s.keep[k] = choose_interface(p, k).side;
  for (int v : p.band) {
    int best = -1;
    for (const NodeSide& side : p.sides[v])
      if (s.keep[side.surface][v] == 0 &&
          (best < 0 || std::abs(side.distance) < reference_distance(p, v, best)))
        best = side.surface;
    for (const NodeSide& side : p.sides[v])
      if (s.keep[side.surface][v] == 0 && side.surface != best)
        s.keep[side.surface][v] = side.distance < 0 ? -1 : 1;
  }
}

}  // namespace

VolumeState volume_reference_state(const TetReference& ref, const AlignOptions& options) {
  const int nv = ref.num_nodes();
  VolumeState s;
  s.x = ref.mesh.nodes;
  s.role.assign(nv, NodeRole::Free);
  s.place.assign(nv, {});
  s.touched.assign(nv, 0);
  for (int v = 0; v < nv; ++v) {
    const BoundaryMotion& b = ref.boundary[v];
    if (ref.topo.nt_offset[v] == ref.topo.nt_offset[v + 1]) {
      s.role[v] = NodeRole::Fixed;  // in no tetrahedron
    } else if (b.kind != BoundaryMotion::Kind::Interior) {
      const bool slides = options.slide_boundary && (b.kind == BoundaryMotion::Kind::Plane ||
                                                     b.kind == BoundaryMotion::Kind::Line);
      s.role[v] = slides ? NodeRole::OnBoundary : NodeRole::Fixed;
    }
  }
  return s;
}

int count_inverted_near(const VolumeProblem& p, const VolumeState& s) {
  int n = 0;
  std::vector<char> seen(p.ref.mesh.num_tets(), 0);
  for (int v : s.touched_nodes)
    for (const int* t = p.ref.topo.tets_begin(v); t != p.ref.topo.tets_end(v); ++t) {
      if (seen[*t]) continue;
      seen[*t] = 1;
      const Tet& q = p.ref.mesh.tets[*t];
      n += !(tet_sigma(s.x[q[0]], s.x[q[1]], s.x[q[2]], s.x[q[3]]) > 0);
    }
  return n;
}

VolumeRunStats run_volume(const VolumeProblem& p, VolumeState& s) {
  VolumeRunStats st;
  TetLocalMesh star;
  Active active{std::vector<char>(p.num_nodes(), 0), {}};
  choose_interfaces(p, s);
  std::vector<char> swapped(p.num_nodes(), 0);
  for (int v : p.band) active.add(v);
  for (int it = 1; it <= p.options.max_iterations; ++it) {
    poll_stop(p.stop, "before a sweep");
    st.iterations = it;
    const int projected = project_pass(p, s, 1.0, false, active, star);
    st.projected += projected;
    const int restored = restore_sides(p, s, active);
    const int moved = smooth_pass(p, s, active, star);
    const bool placed = pending(p, s).empty();
    if (placed && restored == 0 && st.iterations_to_cover < 0) st.iterations_to_cover = it;
    if (placed && restored == 0 && moved == 0) break;
    // Stuck: the choice mended where nodes cannot go, or on to gap repair.
    if (!placed && projected == 0 && moved == 0 && swap_blocked(p, s, swapped, active) == 0) break;
  }
  // Gap repair: epsilon relaxed for what is left, then a tetrahedron with
  // all nodes on the surface allowed, then forced.
  const double floor = p.tuning().gaps.min_eps_scale;
  for (const auto& [scale, flat_ok] :
       {std::pair{0.5, false}, {0.25, false}, {floor, false}, {floor, true}}) {
    if (pending(p, s).empty()) break;
    const int n = project_pass(p, s, scale, flat_ok, active, star);
    st.relaxed += n;
    st.projected += n;
    smooth_pass(p, s, active, star);
  }
  if (!pending(p, s).empty()) {
    st.forced = force_pass(p, s, active);
    untangle(p, s, active, star);
    release_forced(p, s, active);
  }
  untangle(p, s, active, star);
  if (let_go_flat(p, s, active) > 0) untangle(p, s, active, star);
  // What stays inverted: swaps around it, and again.
  for (int round = 0; round < kRepairRounds && count_inverted_near(p, s) > 0; ++round) {
    if (release_inverted(p, s, swapped, active) == 0) break;
    for (double scale : {1.0, 0.5, floor})
      st.projected += project_pass(p, s, scale, false, active, star);
    st.forced += force_pass(p, s, active);
    untangle(p, s, active, star);
    release_forced(p, s, active);
  }
  st.covered = pending(p, s).empty();
  if (st.covered && st.iterations_to_cover < 0) st.iterations_to_cover = st.iterations;
  st.inverted = count_inverted_near(p, s);
  return st;
}

}  // namespace ralign
