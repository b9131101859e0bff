#include "ralign/projecting_smoothing.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "ralign/coverage.hpp"
#include "ralign/gap_repair.hpp"
#include "ralign/prescribed_points.hpp"
#include "ralign/sweep.hpp"

namespace ralign {
namespace {

// A state of the run, kept as the nodes touched so far and their values:
// every other node is as it was when the run started. (On a surface the
// 3-D position and face go with the plane position.)
struct Snapshot {
  std::size_t touched = 0;  // ws.touched_nodes[0 .. touched) at the time
  std::vector<Vec2> pos;
  std::vector<Vec3> pos3;
  std::vector<int> face;
  std::vector<NodeRole> role;
  std::vector<CurvePlace> place;
  std::vector<std::pair<int, CurvePlace>> extra;
  bool covered = false;
  bool valid = false;
};

void take(const Workspace& ws, bool covered, Snapshot& s) {
  s.touched = ws.touched_nodes.size();
  s.pos.clear();
  s.pos3.clear();
  s.face.clear();
  s.role.clear();
  s.place.clear();
  for (int v : ws.touched_nodes) {
    s.pos.push_back(ws.pos[v]);
    if (ws.surface) {
      s.pos3.push_back(ws.pos3[v]);
      s.face.push_back(ws.face[v]);
    }
    s.role.push_back(ws.role[v]);
    s.place.push_back(ws.place[v]);
  }
  s.extra = ws.extra_places;
  s.covered = covered;
  s.valid = true;
}

void restore(Workspace& ws, const Snapshot& s) {
  for (std::size_t i = s.touched; i < ws.touched_nodes.size(); ++i)
    revert_node(ws, ws.touched_nodes[i]);  // touched after the snapshot
  for (std::size_t i = 0; i < s.touched; ++i) {
    const int v = ws.touched_nodes[i];
    ws.pos[v] = s.pos[i];
    if (ws.surface) {
      ws.pos3[v] = s.pos3[i];
      ws.face[v] = s.face[i];
    }
    ws.role[v] = s.role[i];
    ws.place[v] = s.place[i];
  }
  ws.extra_places = s.extra;
}

bool any_forced(const Workspace& ws) {  // a forced node has been moved
  return std::any_of(ws.touched_nodes.begin(), ws.touched_nodes.end(),
                     [&](int v) { return ws.role[v] == NodeRole::Forced; });
}

bool any_active(const Workspace& ws) { return !ws.active_nodes.empty(); }

}  // namespace

RunStats run_projecting_smoothing(Workspace& ws) {
  RunStats st;
  GapRepair repair;
  Snapshot best;
  if (count_inverted(ws) == 0) take(ws, false, best);
  pin_points(ws);
  static const bool trace = std::getenv("RALIGN_TRACE") != nullptr;
  bool at_rest = false;  // covered, valid, nothing left to move
  for (int it = 1; it <= ws.options.max_iterations; ++it) {
    poll_stop(ws.stop, "before a projecting/smoothing sweep");
    release_forced(ws);
    const SweepStats ss = sweep(ws);
    st.iterations = it;
    const bool covered = fully_covered(ws);
    const bool settled = !any_forced(ws) && !any_active(ws);
    // Validity matters once the curves are covered, and only for the first
    // covered state (kept in case later sweeps lose it) and at the end.
    const int inverted = covered && (!best.covered || settled) ? count_inverted(ws) : -1;
    if (inverted == 0 && !best.covered) {
      take(ws, true, best);
      st.iterations_to_cover = it;
    }
    if (trace)
      std::fprintf(
          stderr,
          "sweep %d: visited %d moved %d projected %d extracted %d covered %d inverted %d\n", it,
          ss.visited, ss.moved, ss.projected, ss.extracted, covered, inverted);
    at_rest = inverted == 0 && settled;
    if (at_rest) break;
    if (!covered) {
      pin_points(ws);
      repair_gaps(ws, curve_reports(ws), repair);
    }
  }
  st.forced = repair.forced;
  st.inverted = at_rest ? 0 : count_inverted(ws);
  st.covered = at_rest || fully_covered(ws);
  if ((st.inverted > 0 || !st.covered || any_forced(ws)) && best.valid &&
      (best.covered || st.inverted > 0)) {
    restore(ws, best);
    st.restored = true;
    st.inverted = count_inverted(ws);
    st.covered = best.covered;
  }
  return st;
}

}  // namespace ralign
