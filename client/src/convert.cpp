#include "convert.hpp"

namespace ralign::client {

namespace {

QualitySummary to_quality(const v1::QualitySummary& q) {
  QualitySummary s;
  s.count = q.count();
  s.inverted = q.inverted();
  s.min = q.min();
  s.mean = q.mean();
  s.max = q.max();
  for (int i = 0; i < q.histogram_size() && i < static_cast<int>(s.histogram.size()); ++i) {
    s.histogram[i] = q.histogram(i);
  }
  return s;
}

GlobalEnd to_global_end(v1::GlobalPhase::End e) {
  switch (e) {
    case v1::GlobalPhase::CONVERGED:
      return GlobalEnd::Converged;
    case v1::GlobalPhase::NO_DESCENT:
      return GlobalEnd::NoDescent;
    case v1::GlobalPhase::STEP_LIMIT:
      return GlobalEnd::StepLimit;
    case v1::GlobalPhase::TANGLED:
      return GlobalEnd::Tangled;
    default:  // NOT_RUN, and a server that does not send it
      return GlobalEnd::NotRun;
  }
}

GlobalPhase to_global_phase(const v1::GlobalPhase& g) {
  GlobalPhase out;
  out.end = to_global_end(g.end());
  out.dofs = g.dofs();
  out.newton_steps = g.newton_steps();
  out.cg_iterations = g.cg_iterations();
  out.coarse_level = g.coarse_level();
  out.energy_before = g.energy_before();
  out.energy_after = g.energy_after();
  return out;
}

}  // namespace

void to_proto(const std::vector<CurveSpec>& curves, v1::CurveSet* out) {
  for (const CurveSpec& c : curves) {
    v1::Curve* pc = out->add_curves();
    pc->set_id(c.id);
    pc->set_closed(c.closed);
    pc->mutable_xy()->Reserve(static_cast<int>(2 * c.points.size()));
    for (const Vec2& p : c.points) {
      pc->add_xy(p.x());
      pc->add_xy(p.y());
    }
    pc->mutable_corners()->Add(c.corners.begin(), c.corners.end());
    pc->mutable_prescribed()->Add(c.prescribed.begin(), c.prescribed.end());
    if (!(c.plane == CurvePlane{})) {
      const Vec3 &o = c.plane.origin, &n = c.plane.normal;
      for (int k = 0; k < 3; ++k) {
        pc->mutable_plane()->add_origin(o[k]);
        pc->mutable_plane()->add_normal(n[k]);
      }
    }
  }
}

// Every field by name: one added to AlignOptions stops this from compiling.
void to_proto(const AlignOptions& o, v1::Options* out) {
  const auto& [n, epsilon, max_iterations, slide_boundary, feature_angle, tolerance,
               surface_tolerance, smoothing, target, chain, relax_reference, min_quality, tuning] =
      o;
  (void)tuning;  // not set through the protocol
  out->set_n(n);
  out->set_epsilon(epsilon);
  out->set_max_iterations(max_iterations);
  out->set_slide_boundary(slide_boundary);
  out->set_feature_angle(feature_angle);
  out->set_tolerance(tolerance);
  out->set_surface_tolerance(surface_tolerance);
  out->set_smoothing(smoothing == Smoothing::Global ? v1::Options::GLOBAL : v1::Options::LOCAL);
  out->set_target(target == Target::Reference ? v1::Options::REFERENCE : v1::Options::IDEAL);
  out->set_chain(chain == Chain::Reference ? v1::Options::REFERENCE_CHAIN : v1::Options::PROJECTED);
  out->set_relax_reference(relax_reference);
  out->set_min_quality(min_quality);
}

AlignStatus to_status(v1::StepResult::Status status) {
  switch (status) {
    case v1::StepResult::ALIGNED:
      return AlignStatus::Aligned;
    case v1::StepResult::INCOMPLETE:
      return AlignStatus::Incomplete;
    default:
      return AlignStatus::Rejected;
  }
}

AlignReport to_report(const v1::StepReport& r, v1::StepResult::Status status,
                      const std::string& message) {
  AlignReport a;
  a.status = to_status(status);
  a.message = message;
  for (const v1::CurveReport& pc : r.curves()) {
    CurveReport c;
    c.id = pc.id();
    c.length = pc.length();
    c.coverage = pc.coverage();
    c.nodes_on_curve = pc.nodes_on_curve();
    c.pinned_total = pc.pinned_total();
    c.pinned_met = pc.pinned_met();
    for (const v1::CurveGap& pg : pc.gaps()) {
      CurveGap g;
      g.from_node = pg.from_node();
      g.to_node = pg.to_node();
      g.arc_from = pg.arc_from();
      g.arc_to = pg.arc_to();
      g.from_point = Vec3(pg.from_x(), pg.from_y(), 0);
      g.to_point = Vec3(pg.to_x(), pg.to_y(), 0);
      c.gaps.push_back(g);
    }
    c.nodes = to_vector(pc.nodes());
    a.curves.push_back(std::move(c));
  }
  a.quality_before = to_quality(r.quality_before());
  a.quality_after = to_quality(r.quality_after());
  a.iterations = r.iterations();
  a.nodes_moved = r.nodes_moved();
  a.forced_projections = r.forced_projections();
  a.extractions = r.extractions();
  for (const v1::CurveSnap& s : r.snaps())
    a.snaps.push_back({s.curve(), s.point(), Vec3(s.from_x(), s.from_y(), 0),
                       Vec3(s.to_x(), s.to_y(), 0), s.distance(), s.onto()});
  a.meetings = r.meetings();
  for (const v1::QualityWarning& w : r.warnings())
    a.warnings.push_back(
        {w.triangle(), w.quality(), Vec3(w.x(), w.y(), w.z()), w.why(), w.sliver()});
  a.warm_start = r.warm_start();
  a.fell_back_to_cold = r.fell_back_to_cold();
  a.relaxed_epsilon = r.relaxed_epsilon();
  a.relaxed_reason = r.relaxed_reason();
  a.seconds = r.compute_seconds();
  a.largest_node_move = r.largest_node_move();
  a.largest_curve_move = r.largest_curve_move();
  a.motion_ratio = r.motion_ratio();
  a.global = to_global_phase(r.global_phase());
  return a;
}

}  // namespace ralign::client
