#include "ralign/aligner.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "ralign/coverage.hpp"
#include "ralign/errors.hpp"
#include "ralign/projecting_smoothing.hpp"
#include "ralign/sweep.hpp"
#include "ralign/warm_start.hpp"

namespace ralign {
namespace {

// Fraction of its starting minimum quality below which a warm step is
// compared with a cold alignment.
constexpr double kQualityGuard = 0.85;

Mesh checked(Mesh mesh) {
  const auto issues = check_mesh(mesh, 1);
  if (!issues.empty()) throw MeshError(issues.front().message);
  orient_consistently(mesh);
  return mesh;
}

// A boundary node whose two boundary edges are collinear may slide along them.
bool straight_boundary(const Mesh& mesh, const Topology& topo, int v, Vec2& dir) {
  std::vector<int> nb;
  for (const int* w = topo.neighbours_begin(v); w != topo.neighbours_end(v); ++w)
    if (topo.is_boundary_node[*w]) nb.push_back(*w);
  if (nb.size() != 2) return false;
  const Vec2 a = mesh.xy(nb[0]) - mesh.xy(v), b = mesh.xy(nb[1]) - mesh.xy(v);
  if (std::abs(a.x() * b.y() - a.y() * b.x()) > 1e-9 * a.norm() * b.norm() || a.dot(b) >= 0)
    return false;
  dir = (b - a).normalized();
  return true;
}

// Mean ratio of triangle f; on a surface measured in 3-D, in its own
// plane, negative when flipped against the reference normal.
double quality_at(const Workspace& ws, int f) {
  const Triangle& t = ws.mesh->triangles[f];
  if (!ws.surface) return mean_ratio(ws.pos[t[0]], ws.pos[t[1]], ws.pos[t[2]]);
  const Vec3 &a = ws.pos3[t[0]], &b = ws.pos3[t[1]], &c = ws.pos3[t[2]];
  const double sign = (b - a).cross(c - a).dot(ws.ref_surface->normal(f)) > 0 ? 1 : -1;
  return sign * mean_ratio(a, b, c);
}

// Quality of every triangle: from the starting state's where the run left
// a triangle's nodes in place, when that saves work.
std::vector<double> qualities_of(const Workspace& ws, const std::vector<double>& start) {
  const int nt = ws.mesh->num_triangles();
  if (static_cast<int>(start.size()) == nt && few_touched(ws)) {
    std::vector<double> q = start;
    for (int f : touched_triangles(ws)) q[f] = quality_at(ws, f);
    return q;
  }
  std::vector<double> q(nt);
  for (int f = 0; f < nt; ++f) q[f] = quality_at(ws, f);
  return q;
}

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

}  // namespace

Aligner::Aligner(Mesh reference, AlignOptions options)
    : reference_(checked(std::move(reference))),
      topology_(build_topology(reference_)),
      node_size_(node_sizes(reference_, topology_)),
      options_(options),
      locator_(reference_) {
  planar_ = is_planar(reference_);
  reference_inverted_ = planar_ ? count_inverted(reference_) : 0;
  if (planar_) {
    reference_triangle_quality_ = triangle_qualities(reference_);
  } else {  // a surface: each triangle in its own plane
    for (const Triangle& t : reference_.triangles)
      reference_triangle_quality_.push_back(
          mean_ratio(reference_.nodes[t[0]], reference_.nodes[t[1]], reference_.nodes[t[2]]));
  }
  reference_quality_ = summarize_quality(reference_triangle_quality_);
  reference_state_ = make_reference_state();
  state_ = reference_state_;
}

void Aligner::set_options(const AlignOptions& o) {
  options_ = o;
  reference_state_ = make_reference_state();  // roles follow slide_boundary, feature_angle
}

AlignmentState Aligner::make_reference_state() const {
  AlignmentState s;
  s.positions = reference_.nodes;
  s.quality = reference_quality_;
  s.triangle_quality = reference_triangle_quality_;
  s.has_quality = true;
  const int nv = reference_.num_nodes();
  s.role.assign(nv, NodeRole::Free);
  s.place.assign(nv, {});
  // A node in no triangle has no local mesh to judge a move by: it stays
  // where it is (check_mesh, mesh.hpp), on a plane and on a surface alike.
  for (int v = 0; v < nv; ++v)
    if (topology_.triangles_begin(v) == topology_.triangles_end(v)) s.role[v] = NodeRole::Fixed;
  if (!planar_) {
    const std::vector<char> feature = feature_nodes(reference_, topology_, options_.feature_angle);
    for (int v = 0; v < nv; ++v)
      if (feature[v] || topology_.is_boundary_node[v]) s.role[v] = NodeRole::Fixed;
    return s;
  }
  for (int v = 0; v < nv; ++v) {
    if (!topology_.is_boundary_node[v]) continue;
    Vec2 dir;
    s.role[v] = options_.slide_boundary && straight_boundary(reference_, topology_, v, dir)
                    ? NodeRole::Sliding
                    : NodeRole::Fixed;
  }
  return s;
}

void Aligner::check_inside(const std::vector<Curve>& curves) const {
  for (const Curve& c : curves) {
    for (int s = 0; s < c.num_segments(); ++s) {
      for (int k = 0; k < 8; ++k) {
        const Vec2 p = c.segments[s].eval(k / 8.0);
        if (locator_.locate(reference_, p) < 0) {
          std::ostringstream m;
          m << "curve '" << c.id << "' leaves the mesh near (" << p.x() << ", " << p.y()
            << "), on its segment " << s << " (from point " << s << ")";
          throw CurveError(m.str());
        }
      }
    }
  }
}

bool Aligner::surface_mode(const CurvePlane& plane) const {
  const Vec3 n = plane.normal.normalized();
  return !planar_ || std::abs(n.x()) > 1e-12 || std::abs(n.y()) > 1e-12;
}

void Aligner::check_lift(const std::vector<Curve>& curves, const ReferenceSurface& surface) const {
  for (const Curve& c : curves) {
    for (int s = 0; s < c.num_segments(); ++s) {
      for (int k = 0; k < 8; ++k) {
        const Vec2 p = c.segments[s].eval(k / 8.0);
        SurfacePoint hit;
        const int hits = surface.lift(p, hit);
        if (hits == 1) continue;
        std::ostringstream m;
        m << "curve '" << c.id << "' near (" << p.x() << ", " << p.y() << ") of its plane, segment "
          << s << ": "
          << (hits == 0 ? "leaves the surface (nothing to lift onto along the plane's normal)"
                        : "the surface folds over the plane there (the lift is ambiguous)");
        throw CurveError(m.str());
      }
    }
  }
}

Alignment Aligner::solve(const std::vector<CurveSpec>& specs, Start start) const {
  std::vector<Curve> curves = build_curves(specs);
  const CurvePlane plane = common_plane(specs);
  std::unique_ptr<ReferenceSurface> surface;
  if (surface_mode(plane)) {
    surface = std::make_unique<ReferenceSurface>(reference_, topology_, PlaneFrame::from(plane));
    check_lift(curves, *surface);
  } else {
    check_inside(curves);
  }
  const bool warm = start == Start::Warm && state_.aligned;
  Alignment a = solve_from(warm ? state_ : reference_state_, curves, warm, surface.get());
  if (!warm) return a;
  const bool failed = a.report.status != AlignStatus::Aligned;
  // A warm step that aligns but loses much of the quality it started with
  // (a chain caught in a poor place by the motion) is checked against a cold
  // alignment, and the better of the two is kept.
  const bool dipped =
      !failed && a.report.quality_after.min < kQualityGuard * a.report.quality_before.min;
  if (failed || dipped) {
    const double warm_seconds = a.report.seconds;
    Alignment cold = solve_from(reference_state_, std::move(curves), false, surface.get());
    if (dipped && !(cold.report.status == AlignStatus::Aligned &&
                    cold.report.quality_after.min > a.report.quality_after.min)) {
      a.report.seconds += cold.report.seconds;
      return a;
    }
    cold.report.warm_start = true;
    cold.report.fell_back_to_cold = true;
    cold.report.seconds += warm_seconds;
    // Quality "before" is that of the state this step started from.
    cold.report.quality_before = a.report.quality_before;
    return cold;
  }
  return a;
}

Alignment Aligner::solve_from(const AlignmentState& start, std::vector<Curve> curves, bool warm,
                              const ReferenceSurface* surface) const {
  const auto t0 = std::chrono::steady_clock::now();
  Workspace ws;
  init_workspace(ws, reference_, topology_, node_size_, options_, start, std::move(curves));
  if (surface) {
    ws.surface = true;
    ws.options.tolerance = options_.surface_tolerance;
    ws.ref_surface = surface;
    ws.pos3 = start.positions;
    ws.face.resize(ws.num_nodes());
    for (int v = 0; v < ws.num_nodes(); ++v) {
      ws.face[v] = surface->face_of_node(v);
      ws.pos[v] = surface->plane().to_plane(ws.pos3[v]);
    }
  }
  for (int v = 0; v < ws.num_nodes(); ++v)
    if (ws.role[v] == NodeRole::Sliding)
      straight_boundary(reference_, topology_, v, ws.slide_dir[v]);
  Alignment out;
  AlignReport& r = out.report;
  r.quality_before = start.has_quality ? start.quality : summarize_quality(qualities_of(ws, {}));
  r.warm_start = warm;
  if (warm) {
    carry_to_moved_curves(ws, start.curves);
  } else {
    activate_all(ws);
  }
  const RunStats st = run_projecting_smoothing(ws);
  r.iterations = st.iterations;
  r.iterations_to_cover = st.iterations_to_cover;
  r.forced_projections = st.forced;
  r.curves = curve_reports(ws);
  std::vector<double> q = qualities_of(ws, start.triangle_quality);
  r.quality_after = summarize_quality(q);
  const std::vector<int> touched = ws.touched_nodes;  // the only nodes that can have moved
  out.state = to_state(std::move(ws));
  out.state.quality = r.quality_after;
  out.state.has_quality = true;
  out.state.triangle_quality = std::move(q);
  for (int v : touched) r.nodes_moved += out.state.positions[v] != start.positions[v];
  if (r.quality_after.inverted > 0) {
    r.status = AlignStatus::Rejected;
    r.message = "no untangled mesh could be reached (" + std::to_string(r.quality_after.inverted) +
                " inverted triangles remain)";
  } else if (!fully_covered(r.curves)) {
    r.status = AlignStatus::Incomplete;
    r.message = describe_gaps(r.curves);
  } else {
    r.status = AlignStatus::Aligned;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

AlignReport Aligner::align(const std::vector<CurveSpec>& curves) {
  Alignment a = solve(curves, Start::Cold);
  if (a.report.status == AlignStatus::Aligned) commit(std::move(a.state));
  return a.report;
}

AlignReport Aligner::advance(const std::vector<CurveSpec>& curves) {
  Alignment a = solve(curves, Start::Warm);
  if (a.report.status == AlignStatus::Aligned) commit(std::move(a.state));
  return a.report;
}

void Aligner::commit(AlignmentState state) { state_ = std::move(state); }

void Aligner::reset() { state_ = reference_state_; }

Mesh Aligner::current_mesh() const {
  Mesh m = reference_;
  m.nodes = state_.positions;
  return m;
}

}  // namespace ralign
