#include "chains/chain_alignment.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "global/global_objective.hpp"
#include "global/global_smoothing.hpp"
#include "sweep/coverage.hpp"
#include "sweep/prescribed_points.hpp"
#include "sweep/sweep.hpp"

namespace ralign {
namespace {

CurvePlace link_place(const Curve& curve, int c, const ChainLink& l) {
  if (l.point >= 0) return point_place(curve, c, l.point);
  const int S = curve.num_segments();
  int seg = static_cast<int>(std::floor(l.key));
  double t = l.key - seg;
  if (seg >= S) {
    seg = S - 1;
    t = 1.0;
  }
  return {c, seg, t, -1};
}

// Where the chain's nodes start: a node that was on this curve (by id, with
// as many segments) where it was, if that lies between its neighbours'
// reference keys; a new one at its reference key. Only the first guess of
// the global phase, which does not change its answer.
std::vector<ChainLink> first_guess(const Problem& p, const MeshState& s, const CurveChain& chain) {
  const Curve& curve = p.curves[chain.curve];
  const double S = curve.num_segments();
  const std::vector<ChainLink>& ref = chain.links;
  std::vector<ChainLink> links = ref;
  const int m = static_cast<int>(links.size());
  auto ahead = [&](double from, double to) {  // how far along the curve
    return curve.closed ? std::fmod(to - from + 2 * S, S) : to - from;
  };
  for (int i = 0; i < m; ++i) {
    ChainLink& l = links[i];
    if (l.point >= 0 || !s.on_curve(l.node)) continue;
    const CurvePlace& was = s.place[l.node];
    const Curve& old = p.start.curves.empty() ? curve : p.start.curves[was.curve];
    if (old.id != curve.id || old.num_segments() != curve.num_segments()) continue;
    const double key = curve_key(was);
    const bool first = i == 0 && !curve.closed, last = i == m - 1 && !curve.closed;
    const double lo = ref[(i + m - 1) % m].key, hi = ref[(i + 1) % m].key;
    const bool after_lo = first || (ahead(lo, key) > 0 && ahead(lo, key) < ahead(lo, hi));
    const bool before_hi = last || (ahead(key, hi) > 0 && ahead(key, hi) < ahead(lo, hi));
    if (after_lo && before_hi) l.key = key;
  }
  order_keys(links, curve.closed, S);
  return links;
}

}  // namespace

std::vector<char> chain_candidates(const std::vector<NodeRole>& role) {
  std::vector<char> out(role.size());
  for (size_t v = 0; v < role.size(); ++v)
    out[v] = role[v] != NodeRole::Fixed && role[v] != NodeRole::OnBoundary &&
             role[v] != NodeRole::OnWall;
  return out;
}

namespace {

// How far from the chains the global phase moves nodes: the band of
// Tuning::chains.reach, or with smoothing = global the whole mesh.
int chain_reach(const Problem& p) {
  return p.options.smoothing == Smoothing::Global ? -1 : p.tuning().chains.reach;
}

// A better first guess: the chain nodes' moves spread over the free nodes
// around them (Jacobi on the graph Laplacian, zero at the edge of the
// rings), so the mesh is not left behind where the curves moved.
void spread(const Problem& p, MeshState& s, const std::vector<std::pair<int, Vec2>>& moved) {
  const int rings = p.tuning().chains.spread_rings;
  std::vector<int> slot(s.num_nodes(), -1);  // v's displacement in disp; -1: none (zero)
  std::vector<Vec2> disp;
  std::vector<int> frontier, band;
  for (const auto& [v, d] : moved) {
    if (slot[v] >= 0) {
      disp[slot[v]] = d;
      continue;
    }
    slot[v] = static_cast<int>(disp.size());
    disp.push_back(d);
    frontier.push_back(v);
  }
  for (int r = 0; r < rings; ++r) {
    std::vector<int> next;
    for (int v : frontier)
      for (const int* w = p.topo().neighbours_begin(v); w != p.topo().neighbours_end(v); ++w)
        if (s.role[*w] == NodeRole::Free && slot[*w] < 0) {
          slot[*w] = static_cast<int>(disp.size());
          disp.push_back(Vec2::Zero());
          next.push_back(*w);
          band.push_back(*w);
        }
    frontier = std::move(next);
  }
  std::vector<Vec2> next(band.size());
  for (int it = 0; it < 2 * rings; ++it) {
    for (size_t i = 0; i < band.size(); ++i) {
      const int v = band[i];
      Vec2 sum = Vec2::Zero();
      for (const int* w = p.topo().neighbours_begin(v); w != p.topo().neighbours_end(v); ++w)
        if (slot[*w] >= 0) sum += disp[slot[*w]];
      next[i] = sum / std::max(p.topo().degree(v), 1);
    }
    for (size_t i = 0; i < band.size(); ++i) disp[slot[band[i]]] = next[i];
  }
  for (int v : band) p.geometry.place(s, v, s.pos[v] + disp[slot[v]]);
}

// Roles and places of the chains, their nodes at the links' keys, and the
// mesh beyond the global phase's band back at the reference.
void place_chains(const Problem& p, MeshState& s, const ReferenceChains& chains,
                  const std::vector<std::vector<ChainLink>>& links) {
  for (int v = 0; v < s.num_nodes(); ++v)
    if (s.on_curve(v)) {
      s.role[v] = NodeRole::Free;
      s.place[v] = {};
    }
  s.extra_places.clear();
  std::vector<std::pair<int, Vec2>> moved;  // chain nodes and how far they were put
  for (size_t ci = 0; ci < chains.chains.size(); ++ci) {
    const int c = chains.chains[ci].curve;
    const Curve& curve = p.curves[c];
    for (const ChainLink& l : links[ci]) {
      const CurvePlace pl = link_place(curve, c, l);
      if (s.on_curve(l.node)) {  // a point shared with an earlier curve
        s.extra_places.push_back({l.node, pl});
        continue;
      }
      const Vec2 from = s.pos[l.node];
      p.geometry.place(s, l.node, curve.segments[pl.segment].eval(pl.t));
      moved.push_back({l.node, s.pos[l.node] - from});
      s.role[l.node] = l.point >= 0 ? NodeRole::Pinned : NodeRole::OnCurve;
      s.place[l.node] = pl;
    }
  }
  spread(p, s, moved);
  const int reach = chain_reach(p);
  if (reach < 0) return;
  const std::vector<char> band = moving_nodes(p, s, reach);
  for (int v = 0; v < s.num_nodes(); ++v)
    if (!band[v] && s.movable(v) && s.pos[v] != p.ref.mesh.xy(v))
      p.geometry.put(s, v, p.ref.position(v));
}

// Nodes near a hand-over are drawn towards the curve, the more the nearer:
// the one about to take it and the one that has just left it; one that may
// take a pinned point straight towards the point, by its own weight.
std::vector<Attraction> pulls_of(const Problem& p, const ReferenceChains& chains) {
  std::vector<Attraction> pulls;
  const Tuning::Chains& t = p.tuning().chains;
  for (const NearNode& n : chains.near) {
    const Curve& curve = p.curves[n.curve];
    const CurvePlace pl = link_place(curve, n.curve, {n.node, n.key, n.point});
    const CubicSegment& seg = curve.segments[pl.segment];
    const Vec2 tangent = seg.d1(pl.t).normalized();
    const Vec2 normal = n.point >= 0 ? Vec2::Zero() : Vec2(-tangent.y(), tangent.x());
    const double f = 1.0 - n.margin / t.watch;
    const double weight = n.point >= 0 ? t.pin_pull : t.pull;
    pulls.push_back({n.node, seg.eval(pl.t), normal, weight * f * f});
  }
  return pulls;
}

}  // namespace

RunStats align_to_chains(const Problem& p, MeshState& s, const ReferenceChains& chains) {
  RunStats st;
  std::vector<std::vector<ChainLink>> warm, cold;
  for (const CurveChain& chain : chains.chains) {
    warm.push_back(first_guess(p, s, chain));
    cold.push_back(chain.links);
  }
  const std::vector<Attraction> pulls = pulls_of(p, chains);
  // A triangle of three chain nodes the wrong way round cannot be mended by
  // sliding: its nodes start from their reference keys.
  place_chains(p, s, chains, warm);
  std::vector<char> flip(s.num_nodes(), 0);
  bool any = false;
  for (const auto& links : warm)
    for (const ChainLink& l : links)
      for (const int* f = p.topo().triangles_begin(l.node); f != p.topo().triangles_end(l.node);
           ++f) {
        const Triangle& t = p.ref.mesh.triangles[*f];
        if (s.on_curve(t[0]) && s.on_curve(t[1]) && s.on_curve(t[2]) &&
            p.geometry.inverted(s, *f)) {
          for (int v : t) flip[v] = 1;
          any = true;
        }
      }
  if (any)
    for (size_t ci = 0; ci < warm.size(); ++ci) {
      for (size_t i = 0; i < warm[ci].size(); ++i)
        if (flip[warm[ci][i].node]) warm[ci][i].key = cold[ci][i].key;
      const Curve& curve = p.curves[chains.chains[ci].curve];
      order_keys(warm[ci], curve.closed, curve.num_segments());
    }
  // From where the chain nodes were; if that cannot be untangled (three
  // chain nodes of one triangle the wrong way round, which sliding along
  // the curve cannot mend), from their reference keys.
  bool smoothed = false;
  for (const auto* links : {&warm, &cold}) {
    place_chains(p, s, chains, *links);
    GlobalPhase g = smooth_globally(p, s, chain_reach(p), pulls);
    st.iterations += g.newton_steps;
    g.newton_steps += st.global.newton_steps;  // the try that counts, with the work of both
    g.cg_iterations += st.global.cg_iterations;
    st.global = g;
    smoothed = g.smoothed();
    if (smoothed) break;
  }
  st.covered = fully_covered(p, s);
  // The chain nodes' first places alone are no alignment: the global phase
  // must have untangled and smoothed them.
  st.inverted = smoothed ? count_inverted(p, s) : std::max(1, count_inverted(p, s));
  st.iterations_to_cover = st.covered ? 1 : -1;
  return st;
}

}  // namespace ralign
