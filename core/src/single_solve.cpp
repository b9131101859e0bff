#include "ralign/single_solve.hpp"

#include <chrono>
#include <sstream>

#include "ralign/chain_alignment.hpp"
#include "ralign/coverage.hpp"
#include "ralign/global_smoothing.hpp"
#include "ralign/problem.hpp"
#include "ralign/projecting_smoothing.hpp"
#include "ralign/quality_warnings.hpp"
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

Qualities qualities_of(const Problem& p, const MeshState& s, const AlignmentState& start) {
  const int nt = p.ref.mesh.num_triangles();
  Qualities out;
  if (start.has_quality && static_cast<int>(start.triangle_quality.size()) == nt &&
      s.few_touched()) {
    out.q = start.triangle_quality;
    std::vector<std::pair<double, double>> changes;
    for (int f : touched_triangles(p, s)) {
      const double to = p.geometry.quality(s, f);
      changes.push_back({out.q[f], to});
      out.q[f] = to;
    }
    out.summary = summarize_quality(out.q, start.quality, changes);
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
  if (p.options.smoothing == Smoothing::Global && st.inverted == 0) smooth_globally(p, s);
  return st;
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
  Schedule sched(ref.num_nodes());
  Alignment out;
  AlignReport& r = out.report;
  r.quality_before = start.has_quality ? start.quality : qualities_of(p, s, {}).summary;
  r.warm_start = warm;
  const RunStats st = run(p, s, sched, warm);
  r.iterations = st.iterations;
  r.iterations_to_cover = st.iterations_to_cover;
  r.forced_projections = st.forced;
  r.extractions = st.extracted;
  r.curves = curve_reports(p, s);
  Qualities qs = qualities_of(p, s, start);
  std::vector<double>& q = qs.q;
  r.quality_after = qs.summary;
  r.warnings = quality_warnings(p, s, q, r.quality_after.min, options.min_quality);
  const std::vector<int> touched = s.touched_nodes;  // the only nodes that can have moved
  out.state = to_state(p, std::move(s), std::move(curves));
  out.state.quality = r.quality_after;
  out.state.has_quality = true;
  out.state.triangle_quality = std::move(q);
  for (int v : touched) r.nodes_moved += out.state.positions[v] != start.positions[v];
  set_motion(largest_node_move(start.positions, out.state.positions, touched),
             largest_curve_move(start.curves, out.state.curves), r);
  set_status(r, options.min_quality);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace ralign
