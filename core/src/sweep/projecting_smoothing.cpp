#include "sweep/projecting_smoothing.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "sweep/coverage.hpp"
#include "sweep/gap_repair.hpp"
#include "sweep/prescribed_points.hpp"
#include "sweep/sweep.hpp"

namespace ralign {
namespace {

// A state of the run, kept as the nodes touched so far: every other node
// is as it was when the run started.
struct Snapshot {
  std::size_t touched = 0;  // s.touched_nodes[0 .. touched) at the time
  std::vector<NodeRecord> nodes;
  std::vector<std::pair<int, CurvePlace>> extra;
  bool covered = false;
  bool valid = false;
};

void take(const MeshState& s, bool covered, Snapshot& snap) {
  snap.touched = s.touched_nodes.size();
  snap.nodes.clear();
  for (int v : s.touched_nodes) snap.nodes.push_back(s.record(v));
  snap.extra = s.extra_places;
  snap.covered = covered;
  snap.valid = true;
}

// Puts node v back as it was in the starting state.
void revert_node(const Problem& p, MeshState& s, int v) {
  p.geometry.put(s, v, p.start.positions[v]);
  s.role[v] = p.start.role[v];
  s.place[v] = p.start.place[v];
}

void restore(const Problem& p, MeshState& s, const Snapshot& snap) {
  for (std::size_t i = snap.touched; i < s.touched_nodes.size(); ++i)
    revert_node(p, s, s.touched_nodes[i]);  // touched after the snapshot
  for (std::size_t i = 0; i < snap.touched; ++i) s.restore(s.touched_nodes[i], snap.nodes[i]);
  s.extra_places = snap.extra;
}

bool any_forced(const MeshState& s) {  // a forced node has been moved
  return std::any_of(s.touched_nodes.begin(), s.touched_nodes.end(),
                     [&](int v) { return s.role[v] == NodeRole::Forced; });
}

}  // namespace

RunStats run_projecting_smoothing(const Problem& p, MeshState& s, Schedule& sched) {
  RunStats st;
  GapRepair repair;
  Snapshot best;
  if (count_inverted(p, s) == 0) take(s, false, best);
  pin_points(p, s, sched);
  static const bool trace = std::getenv("RALIGN_TRACE") != nullptr;
  bool at_rest = false;  // covered, valid, nothing left to move
  for (int it = 1; it <= p.options.max_iterations; ++it) {
    poll_stop(p.stop, "between sweeps");
    release_forced(p, s, sched);
    const SweepStats ss = sweep(p, s, sched);
    st.iterations = it;
    st.extracted += ss.extracted;
    const bool covered = fully_covered(p, s);
    // Nothing left to move: on a plane no node is active; on a surface, where
    // a node that moves more than surface_tolerance still wakes its
    // neighbours (the whole mesh is smoothed), no node moved more than the
    // plane's tolerance, so that a surface run stops as a plane run does.
    const bool settled = !p.geometry.is_plane() && ss.largest_move <= p.options.tolerance;
    const bool quiet = !any_forced(s) && (sched.idle() || settled);
    // Validity matters once the curves are covered, and only for the first
    // covered state (kept in case later sweeps lose it) and at the end.
    const int inverted = covered && (!best.covered || quiet) ? count_inverted(p, s) : -1;
    if (inverted == 0 && !best.covered) {
      take(s, true, best);
      st.iterations_to_cover = it;
    }
    if (trace)
      std::fprintf(
          stderr,
          "sweep %d: visited %d moved %d projected %d extracted %d covered %d inverted %d largest "
          "move %.3g forced %d\n",
          it, ss.visited, ss.moved, ss.projected, ss.extracted, covered, inverted, ss.largest_move,
          any_forced(s));
    at_rest = inverted == 0 && quiet;
    if (at_rest) break;
    if (!covered) {
      pin_points(p, s, sched);
      repair_gaps(p, s, sched, curve_reports(p, s), repair);
    }
  }
  st.forced = repair.forced;
  st.inverted = at_rest ? 0 : count_inverted(p, s);
  st.covered = at_rest || fully_covered(p, s);
  if ((st.inverted > 0 || !st.covered || any_forced(s)) && best.valid &&
      (best.covered || st.inverted > 0)) {
    restore(p, s, best);
    st.restored = true;
    st.inverted = count_inverted(p, s);
    st.covered = best.covered;
  }
  return st;
}

}  // namespace ralign
