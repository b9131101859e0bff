#include "ralign/aligner.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include "ralign/coverage.hpp"
#include "ralign/errors.hpp"
#include "ralign/projecting_smoothing.hpp"
#include "ralign/sweep.hpp"
#include "ralign/warm_start.hpp"

namespace ralign {
namespace {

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

QualitySummary quality_of(const Workspace& ws) {
  std::vector<double> q(ws.mesh->triangles.size());
  for (size_t f = 0; f < q.size(); ++f) {
    const Triangle& t = ws.mesh->triangles[f];
    q[f] = mean_ratio(ws.pos[t[0]], ws.pos[t[1]], ws.pos[t[2]]);
  }
  return summarize_quality(q);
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
      options_(options),
      locator_(reference_) {
  reference_inverted_ = count_inverted(reference_);
  state_ = reference_state();
}

AlignmentState Aligner::reference_state() const {
  AlignmentState s;
  s.positions = reference_.nodes;
  const int nv = reference_.num_nodes();
  s.role.assign(nv, NodeRole::Free);
  s.place.assign(nv, {});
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

Alignment Aligner::solve(const std::vector<CurveSpec>& specs, Start start) const {
  std::vector<Curve> curves = build_curves(specs);
  check_inside(curves);
  const bool warm = start == Start::Warm && state_.aligned;
  Alignment a = solve_from(warm ? state_ : reference_state(), curves, warm);
  if (warm && a.report.status != AlignStatus::Aligned) {
    const double warm_seconds = a.report.seconds;
    Alignment cold = solve_from(reference_state(), std::move(curves), false);
    cold.report.warm_start = true;
    cold.report.fell_back_to_cold = true;
    cold.report.seconds += warm_seconds;
    // Quality "before" is that of the state this step started from.
    cold.report.quality_before = a.report.quality_before;
    return cold;
  }
  return a;
}

Alignment Aligner::solve_from(const AlignmentState& start, std::vector<Curve> curves,
                              bool warm) const {
  const auto t0 = std::chrono::steady_clock::now();
  Workspace ws;
  init_workspace(ws, reference_, topology_, options_, start, std::move(curves));
  for (int v = 0; v < ws.num_nodes(); ++v)
    if (ws.role[v] == NodeRole::Sliding) straight_boundary(reference_, topology_, v, ws.slide_dir[v]);
  Alignment out;
  AlignReport& r = out.report;
  r.quality_before = quality_of(ws);
  r.warm_start = warm;
  if (warm) {
    carry_to_moved_curves(ws, start.curves);
  } else {
    std::fill(ws.active.begin(), ws.active.end(), 1);
  }
  const RunStats st = run_projecting_smoothing(ws);
  r.iterations = st.iterations;
  r.forced_projections = st.forced;
  r.curves = curve_reports(ws);
  r.quality_after = quality_of(ws);
  for (int v = 0; v < ws.num_nodes(); ++v) r.nodes_moved += ws.pos[v] != start.positions[v].head<2>();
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
  out.state = to_state(ws);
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

void Aligner::reset() { state_ = reference_state(); }

Mesh Aligner::current_mesh() const {
  Mesh m = reference_;
  m.nodes = state_.positions;
  return m;
}

}  // namespace ralign
