#include "ralign/aligner.hpp"

#include <memory>
#include <utility>

#include "global/relaxed_reference.hpp"
#include "ralign/errors.hpp"
#include "state/step_motion.hpp"
#include "step/aligner_impl.hpp"
#include "step/step_policy.hpp"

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

// The change that leaves `state` as it is (its small parts are a change's
// whole, so an empty change would clear them).
StateChange no_change(const AlignmentState& state) {
  StateChange c;
  c.extra_places = state.extra_places;
  c.curves = state.curves;
  c.aligned = state.aligned;
  c.quality = state.quality;
  c.has_quality = state.has_quality;
  return c;
}

// The largest move of a node from `from` to where `change` puts it.
double largest_node_move(const AlignmentState& from, const StateChange& change) {
  double out = 0;
  for (int i = 0; i < change.size(); ++i)
    out = std::max(out, (change.positions[i] - from.positions[change.nodes[i]]).norm());
  return out;
}

}  // namespace

Aligner::Impl::Impl(Mesh reference, const AlignOptions& o)
    : ref((validate(o), std::move(reference)), o.tuning),
      options(o),
      state(reference_state(ref, options)),
      reference_start(state) {
  relax();
}

AlignOptions Aligner::Impl::solve_options() const {
  AlignOptions o = options;
  Tuning::Global& g = o.tuning.global;
  if (relaxed) g.coarse_after = g.relaxed_coarse_after;
  return o;
}

void Aligner::Impl::relax() {
  relaxed.reset();
  relaxed_start.reset();
  if (std::optional<Mesh> m = relaxed_mesh(ref, options)) {
    relaxed.emplace(std::move(*m), options.tuning);
    relaxed_start = reference_state(*relaxed, options);
  }
}

Aligner::Impl::Prepared Aligner::Impl::prepare(const std::vector<CurveSpec>& specs) const {
  check_curves(specs);
  Prepared out;
  out.plane = common_plane(specs);
  const std::vector<CurveSpec> in_plane = curves_in_plane(solves_ref(), specs);
  if (solves_ref().frame) out.plane = CurvePlane{};
  out.geometry = make_geometry(solves_ref(), out.plane, options.tuning, options.target);
  out.net = connect_curves(in_plane, solves_ref(), out.geometry->is_plane(), options.tuning);
  out.geometry->check_curves(out.net.curves);
  return out;
}

Step Aligner::Impl::solve_once(const Prepared& prep, bool warm, double epsilon_scale,
                               const StopCheck& stop) {
  poll_stop(&stop, warm ? "before a warm solve" : "before a cold solve");
  AlignOptions o = solve_options();
  o.epsilon *= epsilon_scale;
  if (warm) {
    if (!image || !(image_plane == prep.plane)) {
      image_geometry = make_geometry(solves_ref(), prep.plane, options.tuning, options.target);
      image = load_image(*image_geometry, state);
      image_plane = prep.plane;
    }
    return solve_in_place(solves_ref(), o, *prep.geometry, prep.net.curves, state, *image, true,
                          stop);
  }
  // Cold: from the cold start, then said as the change to the committed state.
  const AlignmentState& from = cold_start();
  StartImage cold = load_image(*prep.geometry, from);
  Step s =
      solve_in_place(solves_ref(), o, *prep.geometry, prep.net.curves, from, cold, false, stop);
  AlignmentState reached = from;
  apply_change(reached, std::move(s.change));
  s.change = change_between(state, reached);
  return s;
}

Step Aligner::Impl::step(const std::vector<CurveSpec>& specs, Start start, const StopCheck& stop) {
  const Prepared prep = prepare(specs);
  const bool warm = start == Start::Warm && state.aligned;
  const SolveFrom solve = [&](Start from, double epsilon_scale) {
    return solve_once(prep, from == Start::Warm, epsilon_scale, stop);
  };
  Step s = solve_step(solve, warm ? Start::Warm : Start::Cold, options.tuning,
                      options.chain != Chain::Reference);
  if (s.report.fell_back_to_cold)  // measured from the committed state, not the reference
    set_motion(largest_node_move(state, s.change),
               largest_curve_move(state.curves, s.change.curves), s.report);
  s.report.snaps = prep.net.snaps;
  s.report.meetings = prep.net.meetings;
  if (s.report.status == AlignStatus::Rejected) {
    // Nothing changes, and the report gives the figures of the mesh the step
    // leaves, not those of the tangled one it reached.
    s.change = no_change(state);
    if (state.has_quality) s.report.quality_after = state.quality;
  }
  return s;
}

Aligner::Aligner(Mesh reference, AlignOptions options)
    : impl_(std::make_unique<Impl>(std::move(reference), options)) {}
Aligner::~Aligner() = default;
Aligner::Aligner(Aligner&&) noexcept = default;
Aligner& Aligner::operator=(Aligner&&) noexcept = default;

Step Aligner::step(const std::vector<CurveSpec>& curves, Start start, const StopCheck& stop) {
  return impl_->step(curves, start, stop);
}

Alignment Aligner::solve(const std::vector<CurveSpec>& curves, Start start, const StopCheck& stop) {
  Step s = step(curves, start, stop);
  Alignment out;
  out.report = std::move(s.report);
  out.state = impl_->state;
  apply_change(out.state, std::move(s.change));
  return out;
}

AlignReport Aligner::align(const std::vector<CurveSpec>& curves, const StopCheck& stop) {
  Step s = step(curves, Start::Cold, stop);
  if (s.report.status == AlignStatus::Aligned) commit(std::move(s.change));
  return s.report;
}

AlignReport Aligner::advance(const std::vector<CurveSpec>& curves, const StopCheck& stop) {
  Step s = step(curves, Start::Warm, stop);
  if (s.report.status == AlignStatus::Aligned) commit(std::move(s.change));
  return s.report;
}

StateChange Aligner::commit(StateChange change) {
  Impl& m = *impl_;
  StateChange undo = apply_change(m.state, std::move(change));
  if (m.image) update_image(*m.image_geometry, m.state, undo, *m.image);  // undo names what changed
  return undo;
}

void Aligner::commit(AlignmentState state) {
  impl_->state = std::move(state);
  impl_->image.reset();
}

void Aligner::reset() {
  impl_->state = impl_->reference_start;
  impl_->image.reset();
}

void Aligner::set_options(const AlignOptions& o) {
  validate(o);
  Impl& m = *impl_;
  m.options = o;
  m.image.reset();
  m.reference_start =
      reference_state(m.ref, m.options);  // roles follow slide_boundary, feature_angle
  m.relax();
}

const Mesh& Aligner::reference() const { return impl_->ref.in_space(); }
const AlignOptions& Aligner::options() const { return impl_->options; }
const AlignmentState& Aligner::state() const { return impl_->state; }
int Aligner::reference_inverted() const { return impl_->ref.inverted; }
double Aligner::reference_min_quality() const { return impl_->ref.quality.min; }

Mesh Aligner::current_mesh() const {
  Mesh m = impl_->ref.mesh;
  m.nodes = impl_->state.positions;
  return m;
}

}  // namespace ralign
