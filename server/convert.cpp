#include "convert.hpp"

#include <cmath>
#include <string>

#include "ralign/errors.hpp"
#include "ralign/quality.hpp"

namespace ralign::server {

namespace {

std::string issues_message(const std::vector<MeshIssue>& issues) {
  std::string m = "mesh: ";
  for (std::size_t i = 0; i < issues.size(); ++i) {
    if (i) m += "; ";
    m += issues[i].message;
  }
  return m;
}

void fill_quality(const QualitySummary& q, v1::QualitySummary* out) {
  out->set_count(q.count);
  out->set_inverted(q.inverted);
  out->set_min(q.min);
  out->set_mean(q.mean);
  out->set_max(q.max);
  for (int c : q.histogram) out->add_histogram(c);
}

void append_xyz(const std::vector<Vec3>& p, google::protobuf::RepeatedField<double>* out) {
  out->Reserve(static_cast<int>(3 * p.size()));
  for (const Vec3& v : p) {
    out->Add(v.x());
    out->Add(v.y());
    out->Add(v.z());
  }
}

}  // namespace

io::ReadResult to_mesh(const v1::Mesh& mesh) {
  if (mesh.node_xyz_size() % 3 != 0) {
    throw MeshError("mesh: node_xyz has " + std::to_string(mesh.node_xyz_size()) +
                    " numbers, not 3 per node");
  }
  if (mesh.triangles_size() % 3 != 0) {
    throw MeshError("mesh: triangles has " + std::to_string(mesh.triangles_size()) +
                    " indices, not 3 per triangle");
  }
  io::ReadResult r;
  r.mesh.nodes.resize(mesh.node_xyz_size() / 3);
  for (std::size_t i = 0; i < r.mesh.nodes.size(); ++i) {
    const int k = static_cast<int>(3 * i);
    r.mesh.nodes[i] = Vec3(mesh.node_xyz(k), mesh.node_xyz(k + 1), mesh.node_xyz(k + 2));
  }
  r.mesh.triangles.resize(mesh.triangles_size() / 3);
  for (std::size_t f = 0; f < r.mesh.triangles.size(); ++f) {
    const int k = static_cast<int>(3 * f);
    r.mesh.triangles[f] = {mesh.triangles(k), mesh.triangles(k + 1), mesh.triangles(k + 2)};
  }
  const auto issues = check_mesh(r.mesh);
  if (!issues.empty()) throw MeshError(issues_message(issues));
  r.flipped = orient_consistently(r.mesh);
  r.inverted = count_inverted(r.mesh);
  return r;
}

io::ReadResult to_mesh(const v1::MeshFile& file) {
  const std::string name = file.name().empty() ? "mesh file (" + file.format() + ")" : file.name();
  return io::parse_mesh(file.content(), io::format_from_name(file.format()), name);
}

AlignOptions to_options(const v1::Options& o) {
  AlignOptions a;
  if (o.n() != 0) {
    if (o.n() != 1 && o.n() != 2) {
      throw InputError("options.n must be 1 or 2, got " + std::to_string(o.n()));
    }
    a.n = o.n();
  }
  if (o.epsilon() != 0) {
    if (!(o.epsilon() > 0 && o.epsilon() < 1)) {
      throw InputError("options.epsilon must be in (0, 1), got " + std::to_string(o.epsilon()));
    }
    a.epsilon = o.epsilon();
  }
  if (o.max_iterations() != 0) {
    if (o.max_iterations() < 0) {
      throw InputError("options.max_iterations must be positive, got " +
                       std::to_string(o.max_iterations()));
    }
    a.max_iterations = o.max_iterations();
  }
  if (o.tolerance() != 0) {
    if (!(o.tolerance() > 0 && std::isfinite(o.tolerance()))) {
      throw InputError("options.tolerance must be positive, got " + std::to_string(o.tolerance()));
    }
    a.tolerance = o.tolerance();
  }
  if (o.feature_angle() != 0) {
    if (!(o.feature_angle() > 0 && o.feature_angle() < 180)) {
      throw InputError("options.feature_angle must be in (0, 180) degrees, got " +
                       std::to_string(o.feature_angle()));
    }
    a.feature_angle = o.feature_angle();
  }
  if (o.surface_tolerance() != 0) {
    if (!(o.surface_tolerance() > 0 && std::isfinite(o.surface_tolerance()))) {
      throw InputError("options.surface_tolerance must be positive, got " +
                       std::to_string(o.surface_tolerance()));
    }
    a.surface_tolerance = o.surface_tolerance();
  }
  a.slide_boundary = o.slide_boundary();
  switch (o.smoothing()) {
    case v1::Options::LOCAL:
      a.smoothing = Smoothing::Local;
      break;
    case v1::Options::GLOBAL:
      a.smoothing = Smoothing::Global;
      break;
    default:
      break;
  }
  if (o.target() == v1::Options::IDEAL) a.target = Target::Ideal;
  if (o.target() == v1::Options::REFERENCE) a.target = Target::Reference;
  if (o.chain() == v1::Options::PROJECTED) a.chain = Chain::Projected;
  if (o.chain() == v1::Options::REFERENCE_CHAIN) a.chain = Chain::Reference;
  return a;
}

static CurvePlane to_plane(const v1::Plane& p, const CurvePlane& fallback,
                           const std::string& where) {
  if (p.origin_size() == 0 && p.normal_size() == 0) return fallback;
  CurvePlane out;
  if (p.origin_size() != 0 && p.origin_size() != 3)
    throw CurveError(where + ": plane origin has " + std::to_string(p.origin_size()) +
                     " numbers, not 3");
  if (p.normal_size() != 0 && p.normal_size() != 3)
    throw CurveError(where + ": plane normal has " + std::to_string(p.normal_size()) +
                     " numbers, not 3");
  if (p.origin_size() == 3) out.origin = Vec3(p.origin(0), p.origin(1), p.origin(2));
  if (p.normal_size() == 3) out.normal = Vec3(p.normal(0), p.normal(1), p.normal(2));
  if (!out.origin.allFinite() || !out.normal.allFinite() || out.normal.norm() == 0)
    throw CurveError(where + ": plane normal is zero or not finite");
  return out;
}

std::vector<CurveSpec> to_curves(const v1::CurveSet& set) {
  const CurvePlane set_plane = to_plane(set.plane(), CurvePlane{}, "curve set");
  std::vector<CurveSpec> curves;
  curves.reserve(set.curves_size());
  for (int c = 0; c < set.curves_size(); ++c) {
    const v1::Curve& in = set.curves(c);
    const std::string where = "curve " + std::to_string(c) + " ('" + in.id() + "')";
    if (in.xy_size() % 2 != 0) {
      throw CurveError(where + ": xy has " + std::to_string(in.xy_size()) +
                       " numbers, not 2 per point");
    }
    CurveSpec s;
    s.id = in.id();
    s.closed = in.closed();
    s.points.reserve(in.xy_size() / 2);
    for (int k = 0; k + 1 < in.xy_size(); k += 2) s.points.emplace_back(in.xy(k), in.xy(k + 1));
    s.corners.assign(in.corners().begin(), in.corners().end());
    s.prescribed.assign(in.prescribed().begin(), in.prescribed().end());
    s.plane = to_plane(in.plane(), set_plane, where);
    curves.push_back(std::move(s));
  }
  return curves;
}

void fill_summary(const io::ReadResult& read, v1::MeshSummary* out) {
  const QualitySummary q = summarize_quality(read.mesh);
  out->set_nodes(read.mesh.num_nodes());
  out->set_triangles(read.mesh.num_triangles());
  out->set_inverted(q.inverted);
  out->set_min_quality(q.min);
  out->set_mean_quality(q.mean);
  out->set_flipped(read.flipped);
  for (const auto& w : read.warnings) out->add_warnings(w);
}

void fill_report(const AlignReport& r, v1::StepReport* out) {
  for (const CurveReport& c : r.curves) {
    v1::CurveReport* pc = out->add_curves();
    pc->set_id(c.id);
    pc->set_length(c.length);
    pc->set_coverage(c.coverage);
    pc->set_nodes_on_curve(c.nodes_on_curve);
    pc->set_pinned_total(c.pinned_total);
    pc->set_pinned_met(c.pinned_met);
    for (const CurveGap& g : c.gaps) {
      v1::CurveGap* pg = pc->add_gaps();
      pg->set_from_node(g.from_node);
      pg->set_to_node(g.to_node);
      pg->set_arc_from(g.arc_from);
      pg->set_arc_to(g.arc_to);
      pg->set_from_x(g.from_point.x());
      pg->set_from_y(g.from_point.y());
      pg->set_to_x(g.to_point.x());
      pg->set_to_y(g.to_point.y());
    }
    pc->mutable_nodes()->Add(c.nodes.begin(), c.nodes.end());
  }
  fill_quality(r.quality_before, out->mutable_quality_before());
  fill_quality(r.quality_after, out->mutable_quality_after());
  out->set_iterations(r.iterations);
  out->set_nodes_moved(r.nodes_moved);
  out->set_forced_projections(r.forced_projections);
  out->set_extractions(r.extractions);
  out->set_warm_start(r.warm_start);
  out->set_fell_back_to_cold(r.fell_back_to_cold);
  out->set_compute_seconds(r.seconds);
  out->set_largest_node_move(r.largest_node_move);
  out->set_largest_curve_move(r.largest_curve_move);
  out->set_motion_ratio(r.motion_ratio);
}

namespace {

v1::StepResult::Status to_proto(AlignStatus s) {
  switch (s) {
    case AlignStatus::Aligned:
      return v1::StepResult::ALIGNED;
    case AlignStatus::Incomplete:
      return v1::StepResult::INCOMPLETE;
    case AlignStatus::Rejected:
      return v1::StepResult::REJECTED;
  }
  return v1::StepResult::STATUS_UNSPECIFIED;
}

}  // namespace

void fill_step_result(const StepOutcome& outcome, const std::vector<Vec3>& reference,
                      ResultOptions options, v1::StepResult* out) {
  out->set_status(to_proto(outcome.report.status));
  out->set_message(outcome.report.message);
  out->set_base(v1::StepResult::COMMITTED);
  out->set_session_window(outcome.window);
  fill_report(outcome.report, out->mutable_report());
  const auto& p = outcome.positions;
  if (p.empty()) return;  // rejected: nothing moved
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] == outcome.base[i]) continue;
    out->add_moved_nodes(static_cast<int>(i));
    const Vec3 d = p[i] - outcome.base[i];
    out->add_displacement(d.x());
    out->add_displacement(d.y());
    out->add_displacement(d.z());
    if (options.include_total) {
      const Vec3 t = p[i] - reference[i];
      out->add_total_displacement(t.x());
      out->add_total_displacement(t.y());
      out->add_total_displacement(t.z());
    }
  }
  if (options.include_positions) append_xyz(p, out->mutable_positions());
}

void fill_mesh(const MeshSnapshot& s, v1::GetMeshResponse* out) {
  append_xyz(s.current, out->mutable_current_xyz());
  append_xyz(s.committed, out->mutable_committed_xyz());
  append_xyz(s.reference, out->mutable_reference_xyz());
  out->mutable_triangles()->Reserve(static_cast<int>(3 * s.triangles.size()));
  for (const Triangle& t : s.triangles) {
    out->add_triangles(t[0]);
    out->add_triangles(t[1]);
    out->add_triangles(t[2]);
  }
  out->set_has_window(s.window.has_value());
  out->set_window(s.window.value_or(-1));
  out->set_has_pending(s.has_pending);
}

}  // namespace ralign::server
