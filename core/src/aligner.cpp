#include "ralign/aligner.hpp"

#include <memory>

#include "ralign/curve_network.hpp"
#include "ralign/errors.hpp"
#include "ralign/geometry.hpp"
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
      reference_state_(state_) {}

void Aligner::set_options(const AlignOptions& o) {
  options_ = o;
  reference_state_ = reference_state(ref_, options_);  // roles follow slide_boundary, feature_angle
}

Alignment Aligner::solve(const std::vector<CurveSpec>& specs, Start start,
                         const StopCheck& stop) const {
  check_curves(specs);
  const std::unique_ptr<Geometry> geometry =
      make_geometry(ref_, common_plane(specs), options_.tuning, options_.target);
  const CurveNetwork net = connect_curves(specs, ref_, geometry->is_plane(), options_.tuning);
  const std::vector<Curve>& curves = net.curves;
  geometry->check_curves(curves);
  const bool warm = start == Start::Warm && state_.aligned;
  const SolveFrom solve = [&](Start from, double epsilon_scale) {
    const bool w = from == Start::Warm;
    poll_stop(&stop, w ? "before a warm solve" : "before a cold solve");
    AlignOptions options = options_;
    options.epsilon *= epsilon_scale;
    return solve_from(ref_, options, *geometry, curves, w ? state_ : reference_state_, w, stop);
  };
  Alignment a = solve_step(solve, warm ? Start::Warm : Start::Cold, options_.tuning,
                           options_.chain != Chain::Reference);
  if (a.report.fell_back_to_cold)  // measured from the committed state, not the reference
    set_motion(largest_node_move(state_.positions, a.state.positions),
               largest_curve_move(state_.curves, a.state.curves), a.report);
  a.report.snaps = net.snaps;
  a.report.meetings = net.meetings;
  return a;
}

AlignReport Aligner::align(const std::vector<CurveSpec>& curves, const StopCheck& stop) {
  Alignment a = solve(curves, Start::Cold, stop);
  if (a.report.status == AlignStatus::Aligned) commit(std::move(a.state));
  return a.report;
}

AlignReport Aligner::advance(const std::vector<CurveSpec>& curves, const StopCheck& stop) {
  Alignment a = solve(curves, Start::Warm, stop);
  if (a.report.status == AlignStatus::Aligned) commit(std::move(a.state));
  return a.report;
}

void Aligner::commit(AlignmentState state) { state_ = std::move(state); }

void Aligner::reset() { state_ = reference_state_; }

Mesh Aligner::current_mesh() const {
  Mesh m = ref_.mesh;
  m.nodes = state_.positions;
  return m;
}

}  // namespace ralign
