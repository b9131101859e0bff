#include "convert.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ralign/errors.hpp"
#include "ralign/quality.hpp"

namespace ralign::server {

void fill_quality(const QualitySummary& q, v1::QualitySummary* out) {
  out->set_count(q.count);
  out->set_inverted(q.inverted);
  out->set_min(q.min);
  out->set_mean(q.mean);
  out->set_max(q.max);
  for (int c : q.histogram) out->add_histogram(c);
}

namespace {

v1::GlobalPhase::End to_proto(GlobalEnd e) {
  switch (e) {
    case GlobalEnd::NotRun:
      return v1::GlobalPhase::NOT_RUN;
    case GlobalEnd::Converged:
      return v1::GlobalPhase::CONVERGED;
    case GlobalEnd::NoDescent:
      return v1::GlobalPhase::NO_DESCENT;
    case GlobalEnd::StepLimit:
      return v1::GlobalPhase::STEP_LIMIT;
    case GlobalEnd::Tangled:
      return v1::GlobalPhase::TANGLED;
  }
  return v1::GlobalPhase::END_UNSPECIFIED;
}

void fill_global_phase(const GlobalPhase& g, v1::GlobalPhase* out) {
  out->set_end(to_proto(g.end));
  out->set_dofs(g.dofs);
  out->set_newton_steps(g.newton_steps);
  out->set_cg_iterations(g.cg_iterations);
  out->set_coarse_level(g.coarse_level);
  out->set_energy_before(g.energy_before);
  out->set_energy_after(g.energy_after);
}

void append_xyz(const Vec3* p, std::size_t n, google::protobuf::RepeatedField<double>* out) {
  out->Reserve(out->size() + static_cast<int>(3 * n));
  for (std::size_t i = 0; i < n; ++i) {
    out->Add(p[i].x());
    out->Add(p[i].y());
    out->Add(p[i].z());
  }
}

void append_xyz(const std::vector<Vec3>& p, google::protobuf::RepeatedField<double>* out) {
  append_xyz(p.data(), p.size(), out);
}

}  // namespace

namespace {

// Node coordinates and triangle indices as a mesh; any two containers with
// size() and operator[]. The Aligner checks and orients it (once: on a mesh
// of millions of triangles each pass takes seconds).
template <class Xyz, class Tri>
io::ReadResult arrays_to_mesh(const Xyz& xyz, const Tri& tri) {
  const std::size_t nx = xyz.size(), nt = tri.size();
  if (nx % 3 != 0) {
    throw MeshError("mesh: node_xyz has " + std::to_string(nx) + " numbers, not 3 per node");
  }
  if (nt % 3 != 0) {
    throw MeshError("mesh: triangles has " + std::to_string(nt) + " indices, not 3 per triangle");
  }
  io::ReadResult r;
  r.mesh.nodes.resize(nx / 3);
  for (std::size_t i = 0; i < r.mesh.nodes.size(); ++i) {
    const std::size_t k = 3 * i;
    r.mesh.nodes[i] = Vec3(xyz[k], xyz[k + 1], xyz[k + 2]);
  }
  r.mesh.triangles.resize(nt / 3);
  for (std::size_t f = 0; f < r.mesh.triangles.size(); ++f) {
    const std::size_t k = 3 * f;
    r.mesh.triangles[f] = {tri[k], tri[k + 1], tri[k + 2]};
  }
  return r;
}

}  // namespace

io::ReadResult to_mesh(const v1::Mesh& mesh) {
  return arrays_to_mesh(mesh.node_xyz(), mesh.triangles());
}

io::ReadResult to_mesh(const std::vector<double>& node_xyz, const std::vector<int>& triangles) {
  return arrays_to_mesh(node_xyz, triangles);
}

io::ReadResult to_mesh(const v1::MeshFile& file) {
  const std::string name = file.name().empty() ? "mesh file (" + file.format() + ")" : file.name();
  return io::parse_mesh(file.content(), io::format_from_name(file.format()), name);
}

// A field left 0 (or UNSPECIFIED) keeps the core's default; the values are
// the core's to check (validate), so the server refuses what the CLI does,
// in the same words.
AlignOptions to_options(const v1::Options& o) {
  AlignOptions a;
  auto& [n, epsilon, max_iterations, slide_boundary, feature_angle, tolerance, surface_tolerance,
         smoothing, target, chain, relax_reference, min_quality, tuning] = a;
  (void)tuning;  // not set through the protocol
  if (o.n() != 0) n = o.n();
  if (o.epsilon() != 0) epsilon = o.epsilon();
  if (o.max_iterations() != 0) max_iterations = o.max_iterations();
  slide_boundary = o.slide_boundary();
  if (o.feature_angle() != 0) feature_angle = o.feature_angle();
  if (o.tolerance() != 0) tolerance = o.tolerance();
  if (o.surface_tolerance() != 0) surface_tolerance = o.surface_tolerance();
  if (o.smoothing() == v1::Options::LOCAL) smoothing = Smoothing::Local;
  if (o.smoothing() == v1::Options::GLOBAL) smoothing = Smoothing::Global;
  if (o.target() == v1::Options::IDEAL) target = Target::Ideal;
  if (o.target() == v1::Options::REFERENCE) target = Target::Reference;
  if (o.chain() == v1::Options::PROJECTED) chain = Chain::Projected;
  if (o.chain() == v1::Options::REFERENCE_CHAIN) chain = Chain::Reference;
  relax_reference = o.relax_reference();
  if (o.min_quality() != 0) min_quality = o.min_quality();
  validate(a);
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

int count_flipped(const std::vector<Triangle>& given, const std::vector<Triangle>& oriented) {
  int flipped = 0;
  for (std::size_t f = 0; f < given.size() && f < oriented.size(); ++f) {
    const Triangle &a = given[f], &b = oriented[f];
    const bool same_turn = (a[0] == b[0] && a[1] == b[1]) || (a[0] == b[1] && a[1] == b[2]) ||
                           (a[0] == b[2] && a[1] == b[0]);
    flipped += !same_turn;
  }
  return flipped;
}

void fill_summary(const Mesh& oriented, int flipped, const std::vector<std::string>& warnings,
                  v1::MeshSummary* out) {
  const QualitySummary q = summarize_quality(oriented);
  out->set_nodes(oriented.num_nodes());
  out->set_triangles(oriented.num_triangles());
  out->set_inverted(q.inverted);
  out->set_min_quality(q.min);
  out->set_mean_quality(q.mean);
  out->set_flipped(flipped);
  for (const auto& w : warnings) out->add_warnings(w);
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
  for (const CurveSnap& s : r.snaps) {
    v1::CurveSnap* ps = out->add_snaps();
    ps->set_curve(s.curve);
    ps->set_point(s.point);
    ps->set_from_x(s.from.x());
    ps->set_from_y(s.from.y());
    ps->set_to_x(s.to.x());
    ps->set_to_y(s.to.y());
    ps->set_distance(s.distance);
    ps->set_onto(s.onto);
  }
  out->set_meetings(r.meetings);
  for (const QualityWarning& w : r.warnings) {
    v1::QualityWarning* pw = out->add_warnings();
    pw->set_triangle(w.triangle);
    pw->set_quality(w.quality);
    pw->set_x(w.where.x());
    pw->set_y(w.where.y());
    pw->set_z(w.where.z());
    pw->set_why(w.why);
    pw->set_sliver(w.sliver);
  }
  out->set_warm_start(r.warm_start);
  out->set_fell_back_to_cold(r.fell_back_to_cold);
  out->set_relaxed_epsilon(r.relaxed_epsilon);
  out->set_relaxed_reason(r.relaxed_reason);
  out->set_compute_seconds(r.seconds);
  out->set_largest_node_move(r.largest_node_move);
  out->set_largest_curve_move(r.largest_curve_move);
  out->set_motion_ratio(r.motion_ratio);
  fill_global_phase(r.global, out->mutable_global_phase());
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
  out->set_session_window(outcome.after.window.value_or(-1));
  out->set_base_window(outcome.base_window);
  out->set_base_commit(outcome.base_commit);
  out->set_committed(outcome.committed);
  out->set_commit(outcome.after.commit);
  fill_report(outcome.report, out->mutable_report());
  const std::size_t n = outcome.moved.size();
  out->mutable_moved_nodes()->Reserve(static_cast<int>(n));
  out->mutable_displacement()->Reserve(static_cast<int>(3 * n));
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& p = outcome.moved_to[k];
    out->add_moved_nodes(outcome.moved[k]);
    const Vec3 d = p - outcome.moved_from[k];
    out->add_displacement(d.x());
    out->add_displacement(d.y());
    out->add_displacement(d.z());
    if (options.include_total) {
      const Vec3 t = p - reference[outcome.moved[k]];
      out->add_total_displacement(t.x());
      out->add_total_displacement(t.y());
      out->add_total_displacement(t.z());
    }
    if (options.include_moved_positions) {
      out->add_moved_positions(p.x());
      out->add_moved_positions(p.y());
      out->add_moved_positions(p.z());
    }
  }
  if (options.include_positions) append_xyz(outcome.positions, out->mutable_positions());
}

namespace {

// Everything of GetMeshResponse but the arrays.
void fill_mesh_state(const MeshSnapshot& s, v1::GetMeshResponse* out) {
  out->set_has_window(s.marks.window.has_value());
  out->set_window(s.marks.window.value_or(-1));
  out->set_has_pending(s.has_pending);
  out->set_window_closed(s.marks.closed);
  out->set_committed_window(s.marks.committed_window);
  out->set_commit(s.marks.commit);
  out->set_num_nodes(s.num_nodes);
  out->set_num_triangles(s.num_triangles);
}

void append_triangles(const Triangle* t, std::size_t n,
                      google::protobuf::RepeatedField<google::protobuf::int32>* out) {
  out->Reserve(out->size() + static_cast<int>(3 * n));
  for (std::size_t f = 0; f < n; ++f) out->Add(t[f].begin(), t[f].end());
}

}  // namespace

void fill_mesh(const MeshSnapshot& s, v1::GetMeshResponse* out) {
  append_xyz(s.current, out->mutable_current_xyz());
  append_xyz(s.committed, out->mutable_committed_xyz());
  append_xyz(s.reference, out->mutable_reference_xyz());
  append_triangles(s.triangles.data(), s.triangles.size(), out->mutable_triangles());
  fill_mesh_state(s, out);
}

ArraySelection to_selection(const v1::GetMeshRequest& request) {
  if (!request.select_arrays()) return {};
  ArraySelection a{false, false, false, false};
  for (int k = 0; k < request.arrays_size(); ++k) {
    switch (request.arrays(k)) {
      case v1::CURRENT:
        a.current = true;
        break;
      case v1::COMMITTED:
        a.committed = true;
        break;
      case v1::REFERENCE:
        a.reference = true;
        break;
      case v1::TRIANGLES:
        a.triangles = true;
        break;
      default:
        throw InputError("GetMeshRequest.arrays[" + std::to_string(k) + "]: unknown array " +
                         std::to_string(request.arrays(k)));
    }
  }
  return a;
}

void send_mesh_parts(const MeshSnapshot& s, std::size_t max_bytes,
                     const std::function<bool(const v1::GetMeshResponse&)>& send) {
  v1::GetMeshResponse part;
  fill_mesh_state(s, &part);
  if (!send(part)) return;
  // Whole nodes (3 doubles) and whole triangles (3 ints) a message.
  const std::size_t nodes = std::max<std::size_t>(1, max_bytes / (3 * sizeof(double)));
  const std::size_t triangles = std::max<std::size_t>(1, max_bytes / (3 * sizeof(int)));
  using Field = google::protobuf::RepeatedField<double>* (v1::GetMeshResponse::*)();
  const std::pair<const std::vector<Vec3>*, Field> arrays[] = {
      {&s.current, &v1::GetMeshResponse::mutable_current_xyz},
      {&s.committed, &v1::GetMeshResponse::mutable_committed_xyz},
      {&s.reference, &v1::GetMeshResponse::mutable_reference_xyz}};
  for (const auto& [xyz, field] : arrays) {
    for (std::size_t at = 0; at < xyz->size(); at += nodes) {
      part.Clear();
      const std::size_t n = std::min(nodes, xyz->size() - at);
      append_xyz(xyz->data() + at, n, (part.*field)());
      if (!send(part)) return;
    }
  }
  for (std::size_t at = 0; at < s.triangles.size(); at += triangles) {
    part.Clear();
    append_triangles(s.triangles.data() + at, std::min(triangles, s.triangles.size() - at),
                     part.mutable_triangles());
    if (!send(part)) return;
  }
}

std::string chosen_session_id(const std::string& id) {
  const bool hex = std::all_of(id.begin(), id.end(), [](char c) {
    return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
  });
  if (!id.empty() && (id.size() != 32 || !hex)) {
    throw InputError("session_id '" + id.substr(0, 64) +
                     "' is not 32 lower-case hex digits (or empty: the server picks one)");
  }
  return id;
}

void MeshUpload::add(const v1::CreateSessionRequest& part) {
  const std::string where = "CreateSessionStream message " + std::to_string(parts_);
  if (parts_ > 0 && !part.session_id().empty()) {
    throw InputError(where + ": session_id goes in the first message only");
  }
  if (parts_++ == 0) {
    session_id_ = chosen_session_id(part.session_id());
    kind_ = part.source_case();
    if (kind_ == v1::CreateSessionRequest::SOURCE_NOT_SET) {
      throw InputError(where + ": the first message needs a mesh or a mesh file");
    }
    options_ = to_options(part.options());
    if (kind_ == v1::CreateSessionRequest::kFile) {
      file_.set_format(part.file().format());
      file_.set_name(part.file().name());
    }
  } else if (part.has_options()) {
    throw InputError(where + ": options go in the first message only");
  }
  if (part.source_case() != kind_ &&
      part.source_case() != v1::CreateSessionRequest::SOURCE_NOT_SET) {
    throw InputError(where + ": a " + (kind_ == v1::CreateSessionRequest::kMesh ? "mesh" : "file") +
                     " upload's parts must all be of that kind");
  }
  if (part.has_mesh()) {
    xyz_.insert(xyz_.end(), part.mesh().node_xyz().begin(), part.mesh().node_xyz().end());
    triangles_.insert(triangles_.end(), part.mesh().triangles().begin(),
                      part.mesh().triangles().end());
  } else if (part.has_file()) {
    file_.mutable_content()->append(part.file().content());
  }
}

io::ReadResult MeshUpload::finish() {
  if (parts_ == 0) throw InputError("CreateSessionStream: no message came");
  if (kind_ == v1::CreateSessionRequest::kFile) return to_mesh(file_);
  io::ReadResult r = to_mesh(xyz_, triangles_);
  std::vector<double>().swap(xyz_);  // the mesh holds them now
  std::vector<int>().swap(triangles_);
  return r;
}

}  // namespace ralign::server
