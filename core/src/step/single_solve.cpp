#include "step/single_solve.hpp"

#include <chrono>
#include <sstream>

#include "chains/chain_alignment.hpp"
#include "global/global_smoothing.hpp"
#include "state/step_motion.hpp"
#include "sweep/coverage.hpp"
#include "sweep/problem.hpp"
#include "sweep/projecting_smoothing.hpp"
#include "sweep/quality_warnings.hpp"
#include "sweep/speed_limit.hpp"
#include "sweep/sweep.hpp"
#include "sweep/wall_nodes.hpp"
#include "sweep/warm_start.hpp"

namespace ralign {
namespace {

// Whether the start's qualities (the image's) can be updated where the run
// moved nodes, rather than all computed afresh.
bool updatable(const Problem& p, const MeshState& s, const AlignmentState& start,
               const StartImage& image) {
  return start.has_quality &&
         static_cast<int>(image.quality.size()) == p.ref.mesh.num_triangles() && s.few_touched();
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

std::vector<double> all_qualities(const Problem& p, const MeshState& s) {
  std::vector<double> q(p.ref.mesh.num_triangles());
  for (int f = 0; f < p.ref.mesh.num_triangles(); ++f) q[f] = p.geometry.quality(s, f);
  return q;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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

std::string describe_warnings(const std::vector<QualityWarning>& w) {
  std::ostringstream s;
  for (const QualityWarning& q : w) {
    s << "triangle " << q.triangle << " has quality " << q.quality << " at (" << q.where.x() << ", "
      << q.where.y() << ", " << q.where.z() << ")";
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
  undo(p, s, p.start, changed_nodes(s, p.start));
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
  r.quality_before = p.start.has_quality ? p.start.quality : summarize_quality(all_qualities(p, s));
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

// What the run changed in the start, read off the working state: the
// changed nodes' new values (an untouched node keeps its position bit for
// bit), the new qualities, and the state's small parts.
StateChange change_of(const Problem& p, const MeshState& work, const std::vector<int>& changed) {
  StateChange c;
  c.nodes = changed;
  c.positions.reserve(changed.size());
  c.role.reserve(changed.size());
  c.place.reserve(changed.size());
  for (int v : changed) {
    c.positions.push_back(work.touched[v] ? p.geometry.position(work, v) : p.start.positions[v]);
    c.role.push_back(work.role[v]);
    c.place.push_back(work.place[v]);
  }
  c.extra_places = work.extra_places;
  c.aligned = true;  // a result is aligned to its curves, whatever its status says
  return c;
}

}  // namespace

StartImage load_image(const Geometry& geometry, const AlignmentState& start) {
  StartImage image;
  image.mesh = mesh_state_from(start);
  geometry.load(image.mesh, start.positions);
  if (start.has_quality) image.quality = start.triangle_quality;
  return image;
}

void update_image(const Geometry& geometry, const AlignmentState& state, const StateChange& applied,
                  StartImage& image) {
  for (int v : applied.nodes) {
    geometry.load_node(image.mesh, v, state.positions[v]);
    image.mesh.role[v] = state.role[v];
    image.mesh.place[v] = state.place[v];
  }
  image.mesh.extra_places = state.extra_places;
  if (!state.has_quality) {
    image.quality.clear();
  } else if (applied.whole_quality || image.quality.size() != state.triangle_quality.size()) {
    image.quality = state.triangle_quality;
  } else {
    for (int f : applied.triangles) image.quality[f] = state.triangle_quality[f];
  }
}

Step solve_in_place(const ReferenceMesh& ref, const AlignOptions& options, const Geometry& geometry,
                    std::vector<Curve> curves, const AlignmentState& start, StartImage& image,
                    bool warm, const StopCheck& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  const SegmentIndex index(curves);
  Problem p(ref, options, geometry, curves, index, start);
  p.stop = &stop;
  MeshState& work = image.mesh;
  Step out;
  try {
    out.report = run_and_report(p, work, warm);
  } catch (...) {  // cancelled: the image goes back as it was
    undo(p, work, start, changed_nodes(work, start));
    throw;
  }
  // The qualities: the image's updated where the run moved nodes (and put
  // back below), or all of them afresh.
  std::vector<std::pair<int, double>> before;
  const auto put_back = [&] {
    for (const auto& [f, was] : before) image.quality[f] = was;
    undo(p, work, start, changed_nodes(work, start));
  };
  try {
    const bool in_place = updatable(p, work, start, image);
    std::vector<double> fresh;
    QualitySummary after;
    if (in_place) {
      after = update_qualities(p, work, start.quality, image.quality, before);
    } else {
      fresh = all_qualities(p, work);
      after = summarize_quality(fresh);
    }
    finish_report(p, work, in_place ? image.quality : fresh, after, out.report);
    out.change = change_of(p, work, changed_nodes(work, start));
    if (in_place) {
      out.change.triangles.reserve(before.size());
      out.change.triangle_quality.reserve(before.size());
      for (const auto& [f, was] : before) {
        out.change.triangles.push_back(f);
        out.change.triangle_quality.push_back(image.quality[f]);
      }
    } else {
      out.change.whole_quality = true;
      out.change.triangle_quality = std::move(fresh);
    }
    out.change.curves = std::move(curves);
    out.change.quality = after;
    out.change.has_quality = true;
  } catch (...) {
    put_back();
    throw;
  }
  put_back();
  out.report.seconds = seconds_since(t0);
  return out;
}

}  // namespace ralign
