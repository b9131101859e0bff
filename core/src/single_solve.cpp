#include "ralign/single_solve.hpp"

#include <chrono>
#include <sstream>

#include "ralign/chain_alignment.hpp"
#include "ralign/coverage.hpp"
#include "ralign/global_smoothing.hpp"
#include "ralign/problem.hpp"
#include "ralign/projecting_smoothing.hpp"
#include "ralign/quality_warnings.hpp"
#include "ralign/speed_limit.hpp"
#include "ralign/step_motion.hpp"
#include "ralign/sweep.hpp"
#include "ralign/wall_nodes.hpp"
#include "ralign/warm_start.hpp"

namespace ralign {
namespace {

// Quality of every triangle, and its summary: from the starting state's
// where the run left a triangle's nodes in place, when that saves work.
struct Qualities {
  std::vector<double> q;
  QualitySummary summary;
};

// Whether the start's qualities can be updated where the run moved nodes.
bool updatable(const Problem& p, const MeshState& s, const AlignmentState& start) {
  return start.has_quality &&
         static_cast<int>(start.triangle_quality.size()) == p.ref.mesh.num_triangles() &&
         s.few_touched();
}

// Updates q (the start's qualities) at the triangles of the touched nodes
// and returns the summary; `before` gets each one's old value.
QualitySummary update_qualities(const Problem& p, const MeshState& s,
                                const QualitySummary& start_summary, std::vector<double>& q,
                                std::vector<std::pair<int, double>>& before) {
  const std::vector<int> faces = touched_triangles(p, s);
  std::vector<std::pair<double, double>> changes;
  before.reserve(faces.size());
  changes.reserve(faces.size());
  for (int f : faces) {
    const double to = p.geometry.quality(s, f);
    before.push_back({f, q[f]});
    changes.push_back({q[f], to});
    q[f] = to;
  }
  return summarize_quality(q, start_summary, changes);
}

Qualities qualities_of(const Problem& p, const MeshState& s, const AlignmentState& start) {
  const int nt = p.ref.mesh.num_triangles();
  Qualities out;
  if (updatable(p, s, start)) {
    out.q = start.triangle_quality;
    std::vector<std::pair<int, double>> before;
    out.summary = update_qualities(p, s, start.quality, out.q, before);
    return out;
  }
  out.q.resize(nt);
  for (int f = 0; f < nt; ++f) out.q[f] = p.geometry.quality(s, f);
  out.summary = summarize_quality(out.q);
  return out;
}

std::string describe_gaps(const std::vector<CurveReport>& reports) {
  std::ostringstream s;
  for (const CurveReport& r : reports) {
    for (const CurveGap& g : r.gaps) {
      s << "curve '" << r.id << "' not interpolated between arc " << g.arc_from << " and "
        << g.arc_to << " (near (" << g.from_point.x() << ", " << g.from_point.y() << ")); ";
    }
    if (r.pinned_met < r.pinned_total)
      s << "curve '" << r.id << "': " << r.pinned_total - r.pinned_met
        << " corner/prescribed/end points are not nodes; ";
  }
  return s.str();
}

// The state a run leaves: its positions in space, roles, places, curves.
// Positions are the start's but for the touched nodes, when few are.
AlignmentState to_state(const Problem& p, MeshState&& s, std::vector<Curve>&& curves) {
  AlignmentState out;
  if (s.few_touched() && p.start.positions.size() == static_cast<size_t>(s.num_nodes())) {
    out.positions = p.start.positions;
    for (int v : s.touched_nodes) out.positions[v] = p.geometry.position(s, v);
  } else {
    out.positions.resize(s.num_nodes());
    for (int v = 0; v < s.num_nodes(); ++v) out.positions[v] = p.geometry.position(s, v);
  }
  out.role = std::move(s.role);
  out.place = std::move(s.place);
  out.extra_places = std::move(s.extra_places);
  out.curves = std::move(curves);
  out.aligned = true;
  return out;
}

std::string describe_warnings(const std::vector<QualityWarning>& w) {
  std::ostringstream s;
  for (const QualityWarning& q : w) {
    s << "triangle " << q.triangle << " has quality " << q.quality << " at (" << q.where.x() << ", "
      << q.where.y() << ")";
    if (!q.why.empty()) s << ", " << q.why;
    s << "; ";
  }
  return s.str();
}

// Aligned only with every curve covered, nothing inverted and the minimum
// quality at the floor or above; an aligned result with slivers says so.
void set_status(AlignReport& r, double min_quality) {
  if (r.quality_after.inverted > 0) {
    r.status = AlignStatus::Rejected;
    r.message = "no untangled mesh could be reached (" + std::to_string(r.quality_after.inverted) +
                " inverted triangles remain)";
  } else if (!fully_covered(r.curves)) {
    r.status = AlignStatus::Incomplete;
    r.message = describe_gaps(r.curves);
  } else if (r.quality_after.min < min_quality) {
    r.status = AlignStatus::Incomplete;
    r.message = "minimum quality " + std::to_string(r.quality_after.min) + " is below the floor " +
                std::to_string(min_quality) + ": " + describe_warnings(r.warnings);
  } else {
    r.status = AlignStatus::Aligned;
    if (!r.warnings.empty()) r.message = "aligned, with slivers: " + describe_warnings(r.warnings);
  }
  // Valid and covering, but not at the objective's minimum: said, since the
  // mesh may then depend on where the step started.
  if (r.status != AlignStatus::Rejected && r.global.end == GlobalEnd::StepLimit)
    r.message += std::string(r.message.empty() ? "" : "; ") + "the global phase stopped after " +
                 std::to_string(r.global.newton_steps) + " Newton steps, not converged";
}

// Reference chains (plane meshes; curves that neither meet another curve
// or the boundary nor run along it): aligned when every curve is covered
// and nothing is inverted; otherwise s is back at the start.
bool run_on_reference_chains(const Problem& p, MeshState& s, RunStats& st) {
  if (!s.pos3.empty()) return false;
  for (const Curve& c : p.curves) {  // meetings, boundary pins, wall runs: projecting/smoothing's
    if (!c.wall_runs.empty() || c.pins.size() != c.pinned.size()) return false;
    for (const CurvePin& pin : c.pins)
      if (pin.boundary_loop >= 0) return false;
  }
  const ReferenceChains chains =
      reference_chains(p.ref, p.curves, p.index, chain_candidates(p.start.role), p.tuning());
  if (!chains.failure.empty()) return false;
  st = align_to_chains(p, s, chains);
  if (st.covered && st.inverted == 0) return true;
  s = mesh_state_from(p.start);
  p.geometry.load(s, p.start.positions);
  return false;
}

// The run of a solve: on reference chains, or projecting/smoothing (warm:
// from the carried curve nodes), then the global phase if asked for.
RunStats run(const Problem& p, MeshState& s, Schedule& sched, bool warm) {
  RunStats st;
  if (p.options.chain == Chain::Reference && run_on_reference_chains(p, s, st)) return st;
  if (warm) {
    carry_to_moved_curves(p, s, sched);
  } else {
    sched.activate_all();
  }
  assign_wall_nodes(p, s);
  st = run_projecting_smoothing(p, s, sched);
  if (p.options.smoothing == Smoothing::Global && st.inverted == 0)
    st.global = smooth_globally(p, s);
  if (warm && p.tuning().warm.speed_limit > 0 && st.inverted == 0) {
    const double cap = p.tuning().warm.speed_limit * largest_curve_move(p.start.curves, p.curves);
    limit_free_node_speed(p, s, cap, p.tuning().warm.speed_floor);
  }
  return st;
}

// The run of a solve on s (p.start loaded) and the report's figures of the
// run itself.
AlignReport run_and_report(const Problem& p, MeshState& s, bool warm) {
  Schedule sched(p.ref.num_nodes());
  AlignReport r;
  r.quality_before = p.start.has_quality ? p.start.quality : qualities_of(p, s, {}).summary;
  r.warm_start = warm;
  const RunStats st = run(p, s, sched, warm);
  r.iterations = st.iterations;
  r.iterations_to_cover = st.iterations_to_cover;
  r.forced_projections = st.forced;
  r.extractions = st.extracted;
  r.global = st.global;
  r.curves = curve_reports(p, s);
  return r;
}

// The rest of the report from the qualities after the run (q, summarised):
// warnings, the nodes moved and the motion, the status.
void finish_report(const Problem& p, const MeshState& s, const std::vector<double>& q,
                   const QualitySummary& after, AlignReport& r) {
  r.quality_after = after;
  r.warnings = quality_warnings(p, s, q, after.min, p.options.min_quality);
  double node_move = 0;  // the touched nodes are the only ones that can have moved
  for (int v : s.touched_nodes) {
    const Vec3 d = p.geometry.position(s, v) - p.start.positions[v];
    r.nodes_moved += !d.isZero(0.0);
    node_move = std::max(node_move, d.norm());
  }
  set_motion(node_move, largest_curve_move(p.start.curves, p.curves), r);
  set_status(r, p.options.min_quality);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool same_place(const CurvePlace& a, const CurvePlace& b) {
  return a.curve == b.curve && a.segment == b.segment && a.t == b.t && a.pin == b.pin;
}

// The nodes where a working state differs from the state it was loaded
// from: the touched ones (every move touches), and those whose role or
// curve place changed without a move. Role assignments do not touch: a wall
// node released by assign_wall_nodes, a forced node that becomes on-curve
// where it is. The scan reads the roles only, a byte a node.
std::vector<int> changed_nodes(const MeshState& s, const AlignmentState& from) {
  std::vector<int> out = s.touched_nodes;
  for (int v = 0; v < s.num_nodes(); ++v) {
    if (s.touched[v]) continue;
    const bool curve = is_curve_role(s.role[v]) || is_curve_role(from.role[v]);
    if (s.role[v] != from.role[v] || (curve && !same_place(s.place[v], from.place[v])))
      out.push_back(v);
  }
  return out;
}

void forget_touches(MeshState& s) {
  for (int v : s.touched_nodes) s.touched[v] = 0;
  s.touched_nodes.clear();
}

// Puts the working state back as `state` has it; `changed` is
// changed_nodes(work, state).
void undo(const Problem& p, MeshState& work, const AlignmentState& state,
          const std::vector<int>& changed) {
  for (int v : changed) {
    p.geometry.load_node(work, v, state.positions[v]);
    work.role[v] = state.role[v];
    work.place[v] = state.place[v];
  }
  work.extra_places = state.extra_places;
  forget_touches(work);
}

// Writes the working state's changes (`changed`, as for undo) into `state`
// (a result is aligned: not tangled, whatever its status says); `done`: the
// working state is then `state`'s image, its touches forgotten. Its one
// allocation comes before any write, so it cannot fail half-way.
void write_back(const Problem& p, MeshState& work, AlignmentState& state,
                const std::vector<int>& changed, bool done) {
  std::vector<std::pair<int, CurvePlace>> extra = work.extra_places;
  for (int v : changed) {
    state.positions[v] = p.geometry.position(work, v);
    state.role[v] = work.role[v];
    state.place[v] = work.place[v];
  }
  state.extra_places.swap(extra);
  state.aligned = true;
  if (!done) return;
  // As Geometry::load would give them (on a surface a node's face is its
  // reference one again), so the next step starts where solve_from would.
  for (int v : changed) p.geometry.load_node(work, v, state.positions[v]);
  forget_touches(work);
}

}  // namespace

Alignment solve_from(const ReferenceMesh& ref, const AlignOptions& options,
                     const Geometry& geometry, std::vector<Curve> curves,
                     const AlignmentState& start, bool warm, const StopCheck& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  const SegmentIndex index(curves);
  Problem p(ref, options, geometry, curves, index, start);
  p.stop = &stop;
  MeshState s = mesh_state_from(start);
  geometry.load(s, start.positions);
  Alignment out;
  out.report = run_and_report(p, s, warm);
  Qualities qs = qualities_of(p, s, start);
  finish_report(p, s, qs.q, qs.summary, out.report);
  out.state = to_state(p, std::move(s), std::move(curves));
  out.state.quality = qs.summary;
  out.state.has_quality = true;
  out.state.triangle_quality = std::move(qs.q);
  out.report.seconds = seconds_since(t0);
  return out;
}

InPlaceResult advance_in_place(const ReferenceMesh& ref, const AlignOptions& options,
                               const Geometry& geometry, std::vector<Curve> curves,
                               AlignmentState& state, MeshState& work, const KeepTest& keep,
                               const StopCheck& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  InPlaceResult out;
  const SegmentIndex index(curves);
  Problem p(ref, options, geometry, curves, index, state);
  p.stop = &stop;
  try {
    out.report = run_and_report(p, work, true);
  } catch (...) {  // cancelled: nothing of the step stays
    undo(p, work, state, changed_nodes(work, state));
    throw;
  }
  // The qualities as solve_from finds them: updated where the step moved
  // nodes (put back if the step is not kept), or all of them afresh.
  std::vector<double>& q = state.triangle_quality;
  const bool in_place = updatable(p, work, state);
  std::vector<std::pair<int, double>> before;
  Qualities fresh;
  QualitySummary after;
  std::vector<int> changed;
  // Whatever fails below (memory) leaves state and work as they were.
  const auto put_back = [&] {
    for (const auto& [f, was] : before) q[f] = was;
    undo(p, work, state, changed.empty() ? changed_nodes(work, state) : changed);
  };
  try {
    if (in_place) {
      after = update_qualities(p, work, state.quality, q, before);
    } else {
      fresh = qualities_of(p, work, {});
      after = fresh.summary;
    }
    finish_report(p, work, in_place ? q : fresh.q, after, out.report);
    out.report.seconds = seconds_since(t0);
    changed = changed_nodes(work, state);
    if (!keep(out.report)) {  // the result as solve_from gives it, then all put back
      Alignment a;
      a.report = out.report;
      a.state = state;
      write_back(p, work, a.state, changed, false);
      a.state.curves = std::move(curves);
      a.state.quality = after;
      a.state.has_quality = true;
      if (!in_place) a.state.triangle_quality = std::move(fresh.q);
      put_back();
      out.result = std::move(a);
      return out;
    }
  } catch (...) {
    put_back();
    throw;
  }
  write_back(p, work, state, changed, true);
  state.curves = std::move(curves);
  state.quality = after;
  state.has_quality = true;
  if (!in_place) state.triangle_quality = std::move(fresh.q);
  state.aligned = true;
  out.kept = true;
  return out;
}

}  // namespace ralign
