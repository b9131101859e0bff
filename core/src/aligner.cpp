#include "ralign/aligner.hpp"

#include <memory>
#include <utility>

#include "ralign/curve_network.hpp"
#include "ralign/errors.hpp"
#include "ralign/geometry.hpp"
#include "ralign/relaxed_reference.hpp"
#include "ralign/step_motion.hpp"

namespace ralign {
namespace {

// All curves of a document share one plane.
CurvePlane common_plane(const std::vector<CurveSpec>& specs) {
  if (specs.empty()) return {};
  for (const CurveSpec& c : specs)
    if (!(c.plane == specs.front().plane))
      throw CurveError("curve '" + c.id + "' is drawn in another plane than curve '" +
                       specs.front().id + "': the curves of a document share one plane");
  if (!(specs.front().plane.normal.norm() > 0))
    throw CurveError("curve '" + specs.front().id + "': the plane's normal is zero");
  return specs.front().plane;
}

}  // namespace

Aligner::Aligner(Mesh reference, AlignOptions options)
    : ref_(std::move(reference), options.tuning),
      options_(options),
      state_(reference_state(ref_, options_)),
      reference_state_(state_) {
  relax();
}

void Aligner::set_options(const AlignOptions& o) {
  options_ = o;
  work_.reset();
  reference_state_ = reference_state(ref_, options_);  // roles follow slide_boundary, feature_angle
  relax();
}

AlignOptions Aligner::solve_options() const {
  AlignOptions o = options_;
  Tuning::Global& g = o.tuning.global;
  if (relaxed_) g.coarse_after = g.relaxed_coarse_after;
  return o;
}

void Aligner::relax() {
  relaxed_.reset();
  relaxed_start_.reset();
  if (std::optional<Mesh> m = relaxed_mesh(ref_, options_)) {
    relaxed_.emplace(std::move(*m), options_.tuning);
    relaxed_start_ = reference_state(*relaxed_, options_);
  }
}

Aligner::Prepared Aligner::prepare(const std::vector<CurveSpec>& specs) const {
  check_curves(specs);
  Prepared out;
  out.plane = common_plane(specs);
  out.geometry = make_geometry(solves_ref(), out.plane, options_.tuning, options_.target);
  out.net = connect_curves(specs, solves_ref(), out.geometry->is_plane(), options_.tuning);
  out.geometry->check_curves(out.net.curves);
  return out;
}

Alignment Aligner::solve(const std::vector<CurveSpec>& specs, Start start,
                         const StopCheck& stop) const {
  return solve_prepared(prepare(specs), start, stop, std::nullopt);
}

Alignment Aligner::solve_prepared(const Prepared& prep, Start start, const StopCheck& stop,
                                  std::optional<Alignment> first_warm) const {
  const std::vector<Curve>& curves = prep.net.curves;
  const bool warm = start == Start::Warm && state_.aligned;
  const SolveFrom solve = [&](Start from, double epsilon_scale) {
    const bool w = from == Start::Warm;
    if (w && epsilon_scale == 1.0 && first_warm) {  // solved already
      Alignment a = std::move(*first_warm);
      first_warm.reset();
      return a;
    }
    poll_stop(&stop, w ? "before a warm solve" : "before a cold solve");
    AlignOptions options = solve_options();
    options.epsilon *= epsilon_scale;
    return solve_from(solves_ref(), options, *prep.geometry, curves, w ? state_ : cold_start(), w,
                      stop);
  };
  Alignment a = solve_step(solve, warm ? Start::Warm : Start::Cold, options_.tuning,
                           options_.chain != Chain::Reference);
  if (a.report.fell_back_to_cold)  // measured from the committed state, not the reference
    set_motion(largest_node_move(state_.positions, a.state.positions),
               largest_curve_move(state_.curves, a.state.curves), a.report);
  a.report.snaps = prep.net.snaps;
  a.report.meetings = prep.net.meetings;
  return a;
}

AlignReport Aligner::align(const std::vector<CurveSpec>& curves, const StopCheck& stop) {
  Alignment a = solve(curves, Start::Cold, stop);
  if (a.report.status == AlignStatus::Aligned) commit(std::move(a.state));
  return a.report;
}

AlignReport Aligner::advance(const std::vector<CurveSpec>& curves, const StopCheck& stop) {
  if (!state_.aligned || options_.chain != Chain::Projected) {
    Alignment a = solve(curves, Start::Warm, stop);
    if (a.report.status == AlignStatus::Aligned) commit(std::move(a.state));
    return a.report;
  }
  // The warm solve runs in place on the committed state: a step the policy
  // keeps as it is costs what it moves, not copies of the mesh. Any other
  // goes on through the policy from that warm result.
  const Prepared prep = prepare(curves);
  if (!work_ || !(work_plane_ == prep.plane)) {
    work_ = mesh_state_from(state_);
    prep.geometry->load(*work_, state_.positions);
    work_plane_ = prep.plane;
  }
  poll_stop(&stop, "before a warm solve");
  const KeepTest keep = [&](const AlignReport& r) { return warm_is_final(r, options_.tuning); };
  InPlaceResult r = advance_in_place(solves_ref(), solve_options(), *prep.geometry, prep.net.curves,
                                     state_, *work_, keep, stop);
  if (r.kept) {
    r.report.snaps = prep.net.snaps;
    r.report.meetings = prep.net.meetings;
    return r.report;
  }
  Alignment a = solve_prepared(prep, Start::Warm, stop, std::move(r.result));
  if (a.report.status == AlignStatus::Aligned) commit(std::move(a.state));
  return a.report;
}

void Aligner::commit(AlignmentState state) {
  state_ = std::move(state);
  work_.reset();
}

AlignmentState Aligner::exchange(AlignmentState state) {
  std::swap(state_, state);
  work_.reset();
  return state;
}

void Aligner::reset() {
  state_ = reference_state_;
  work_.reset();
}

Mesh Aligner::current_mesh() const {
  Mesh m = ref_.mesh;
  m.nodes = state_.positions;
  return m;
}

}  // namespace ralign
