#include "ralign/tet_aligner.hpp"

#include <chrono>
#include <set>
#include <sstream>

#include "metric/tet_quality.hpp"
#include "ralign/errors.hpp"
#include "step/tet_aligner_impl.hpp"
#include "volume/interface_report.hpp"
#include "volume/volume_run.hpp"

namespace ralign {
namespace {

constexpr int kMaxGapsNamed = 3;

// The smooth surfaces of a document: ids non-empty and unique, every
// vertex within the mesh's box.
std::vector<SmoothSurface> build_surfaces(const std::vector<SurfaceSpec>& specs,
                                          const TetReference& ref) {
  Box3 box;
  for (const Vec3& x : ref.mesh.nodes) box.extend(x);
  const double pad = 1e-9 * (box.hi - box.lo).norm();
  std::set<std::string> ids;
  std::vector<SmoothSurface> out;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const SurfaceSpec& spec = specs[i];
    const std::string name = spec.id.empty() ? "surface " + std::to_string(i) : "'" + spec.id + "'";
    if (spec.id.empty()) throw InputError(name + ": the id is empty");
    if (!ids.insert(spec.id).second) throw InputError("surface " + name + " is given twice");
    for (int v = 0; v < spec.triangulation.num_nodes(); ++v) {
      const Vec3& x = spec.triangulation.nodes[v];
      if ((x.array() < box.lo.array() - pad).any() || (x.array() > box.hi.array() + pad).any()) {
        std::ostringstream s;
        s << "surface " << name << ": vertex " << v << " (" << x.x() << ", " << x.y() << ", "
          << x.z() << ") is outside the mesh";
        throw InputError(s.str());
      }
    }
    out.emplace_back(spec);
  }
  return out;
}

AlignmentState to_state(VolumeState&& s, std::vector<double> q) {
  AlignmentState out;
  out.positions = std::move(s.x);
  out.role = std::move(s.role);
  out.place.resize(out.role.size());
  for (std::size_t v = 0; v < out.role.size(); ++v) {
    const SurfacePlace& p = s.place[v];
    out.place[v] = CurvePlace{p.surface, p.face, p.u, p.pin};
  }
  out.aligned = true;
  out.quality = summarize_quality(q);
  out.has_quality = true;
  out.triangle_quality = std::move(q);
  return out;
}

std::vector<double> qualities_of(const TetReference& ref, const VolumeState& s) {
  std::vector<double> q(ref.mesh.num_tets());
  for (int t = 0; t < ref.mesh.num_tets(); ++t) {
    const Tet& k = ref.mesh.tets[t];
    q[t] = mean_ratio(s.x[k[0]], s.x[k[1]], s.x[k[2]], s.x[k[3]]);
  }
  return q;
}

// The tetrahedra far below the reference mesh's own minimum (or below the
// floor), worst first, with where they are.
std::vector<QualityWarning> warnings_of(const TetReference& ref, const VolumeState& s,
                                        const std::vector<double>& q, const AlignOptions& o) {
  const double threshold = std::max(o.tuning.sliver_fraction * ref.quality.min, o.min_quality);
  std::vector<int> below;
  for (int t = 0; t < static_cast<int>(q.size()); ++t)
    if (q[t] < threshold) below.push_back(t);
  std::sort(below.begin(), below.end(),
            [&](int a, int b) { return q[a] < q[b] || (q[a] == q[b] && a < b); });
  if (static_cast<int>(below.size()) > o.tuning.max_warnings) below.resize(o.tuning.max_warnings);
  std::vector<QualityWarning> out;
  for (int t : below) {
    const Tet& k = ref.mesh.tets[t];
    const Vec3 c = (s.x[k[0]] + s.x[k[1]] + s.x[k[2]] + s.x[k[3]]) / 4.0;
    out.push_back({t, q[t], c, ""});
  }
  return out;
}

std::string describe(const std::vector<SurfaceReport>& surfaces) {
  std::ostringstream s;
  for (const SurfaceReport& r : surfaces) {
    if (surface_aligned(r)) continue;
    s << "surface '" << r.id << "': ";
    if (r.crossing_tets > 0) {
      s << r.crossing_tets << " tetrahedra cross it (near";
      for (std::size_t i = 0; i < r.crossing_at.size() && i < kMaxGapsNamed; ++i)
        s << " (" << r.crossing_at[i].x() << ", " << r.crossing_at[i].y() << ", "
          << r.crossing_at[i].z() << ")";
      s << "); ";
    }
    if (!r.watertight)
      s << "its " << r.faces << " mesh faces are not a watertight triangulation with its "
        << "topology (Euler characteristic " << r.euler << ", the surface's " << r.expected_euler
        << "); ";
    if (r.pinned_met < r.pinned_total)
      s << r.pinned_total - r.pinned_met << " corner/prescribed points are not nodes; ";
  }
  return s.str();
}

int count_flat(const std::vector<double>& q, double flat) {
  int n = 0;
  for (double x : q) n += x > 0 && x < flat;
  return n;
}

void set_status(AlignReport& r, const AlignOptions& o, int flat) {
  const double min_quality = o.min_quality;
  bool all = true;
  for (const SurfaceReport& s : r.surfaces) all &= surface_aligned(s);
  if (r.quality_after.inverted > 0) {
    r.status = AlignStatus::Rejected;
    r.message = "no untangled mesh could be reached (" + std::to_string(r.quality_after.inverted) +
                " inverted tetrahedra remain)";
  } else if (!all) {
    r.status = AlignStatus::Incomplete;
    r.message = describe(r.surfaces);
  } else if (flat > 0) {
    const Vec3& at = r.warnings.front().where;
    std::ostringstream m;
    m << flat << " tetrahedra are flat (mean ratio below " << o.tuning.flat_quality
      << "), the worst near (" << at.x() << ", " << at.y() << ", " << at.z() << ")";
    r.status = AlignStatus::Incomplete;
    r.message = m.str();
  } else if (r.quality_after.min < min_quality) {
    r.status = AlignStatus::Incomplete;
    r.message = "minimum quality " + std::to_string(r.quality_after.min) + " is below the floor " +
                std::to_string(min_quality);
  } else {
    r.status = AlignStatus::Aligned;
    if (!r.warnings.empty())
      r.message = "aligned, with " + std::to_string(r.warnings.size()) + " slivers";
  }
}

}  // namespace

TetAligner::Impl::Impl(TetMesh reference, const AlignOptions& o)
    : ref((validate(o), std::move(reference)), o.tuning), options(o) {
  VolumeState s = volume_reference_state(ref, options);
  state = to_state(std::move(s), ref.tet_quality);
  state.aligned = false;
  reference_start = state;
}

TetAligner::TetAligner(TetMesh reference, AlignOptions options)
    : impl_(std::make_unique<Impl>(std::move(reference), options)) {}
TetAligner::~TetAligner() = default;
TetAligner::TetAligner(TetAligner&&) noexcept = default;
TetAligner& TetAligner::operator=(TetAligner&&) noexcept = default;

Alignment TetAligner::solve(const std::vector<SurfaceSpec>& specs, const StopCheck& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  const Impl& m = *impl_;
  const std::vector<SmoothSurface> surfaces = build_surfaces(specs, m.ref);
  VolumeProblem p(m.ref, m.options, surfaces);
  p.stop = &stop;
  VolumeState s = volume_reference_state(m.ref, m.options);
  const VolumeRunStats st = run_volume(p, s);
  Alignment out;
  AlignReport& r = out.report;
  r.quality_before = m.ref.quality;
  r.iterations = st.iterations;
  r.iterations_to_cover = st.iterations_to_cover;
  r.forced_projections = st.forced;
  r.relaxed_epsilon = st.relaxed > 0;
  for (int k = 0; k < static_cast<int>(surfaces.size()); ++k)
    r.surfaces.push_back(surface_report(p, s, k));
  for (int v : s.touched_nodes) {
    const double d = (s.x[v] - m.ref.mesh.nodes[v]).norm();
    r.nodes_moved += d > 0;
    r.largest_node_move = std::max(r.largest_node_move, d);
  }
  std::vector<double> q = qualities_of(m.ref, s);
  r.quality_after = summarize_quality(q);
  r.warnings = warnings_of(m.ref, s, q, m.options);
  set_status(r, m.options, count_flat(q, m.options.tuning.flat_quality));
  out.state = to_state(std::move(s), std::move(q));
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

AlignReport TetAligner::align(const std::vector<SurfaceSpec>& surfaces, const StopCheck& stop) {
  Alignment a = solve(surfaces, stop);
  if (a.report.status == AlignStatus::Aligned) commit(std::move(a.state));
  return a.report;
}

void TetAligner::commit(AlignmentState state) { impl_->state = std::move(state); }
void TetAligner::reset() { impl_->state = impl_->reference_start; }
const TetMesh& TetAligner::reference() const { return impl_->ref.mesh; }
const AlignOptions& TetAligner::options() const { return impl_->options; }
const AlignmentState& TetAligner::state() const { return impl_->state; }
int TetAligner::reference_inverted() const { return impl_->ref.inverted; }
int TetAligner::reference_flipped() const { return impl_->ref.flipped; }
double TetAligner::reference_min_quality() const { return impl_->ref.quality.min; }

TetMesh TetAligner::current_mesh() const {
  TetMesh m = impl_->ref.mesh;
  m.nodes = impl_->state.positions;
  return m;
}

}  // namespace ralign
