#include "e2e_support.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "mesh/topology.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/quality.hpp"
#include "step/aligner_impl.hpp"

namespace ralign::e2e {
namespace {

double distance_to_curve(const Curve& c, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const CubicSegment& s : c.segments)
    best = std::min(best, (s.eval(s.closest_t(p)) - p).norm());
  return best;
}

// Uniform in [-1, 1] from the raw 32-bit output: the same numbers on every
// standard library (uniform_real_distribution is implementation-defined).
double symmetric_unit(std::mt19937& g) {
  return 2.0 * (static_cast<double>(g()) / 4294967295.0) - 1.0;
}

// How close to its curve a node must be: on it, or for a boundary node where
// a curve runs along or leaves the boundary, within the wall tolerance.
double curve_tolerance(const ReferenceMesh& ref, int v) {
  return ref.topo.is_boundary_node[v] ? Tuning{}.wall_tolerance * ref.node_size[v] : 1e-9;
}

void expect_curve_interpolated(const std::string& name, const Curve& curve, const CurveReport& r,
                               const Mesh& mesh, const ReferenceMesh& ref) {
  const Topology& topo = ref.topo;
  EXPECT_EQ(r.coverage, 1.0) << name << ": curve '" << r.id << "'";
  EXPECT_TRUE(r.gaps.empty()) << name << ": curve '" << r.id << "' has " << r.gaps.size()
                              << " gaps, the first from arc " << r.gaps.front().arc_from << " to "
                              << r.gaps.front().arc_to;
  EXPECT_EQ(r.pinned_met, r.pinned_total) << name << ": curve '" << r.id << "'";
  EXPECT_EQ(r.nodes_on_curve, static_cast<int>(r.nodes.size()));
  ASSERT_GE(r.nodes.size(), 2u) << name << ": curve '" << r.id << "'";
  for (int v : r.nodes)
    EXPECT_LT(distance_to_curve(curve, mesh.xy(v)), curve_tolerance(ref, v))
        << name << ": node " << v << " listed on curve '" << r.id << "' is off it";
  for (size_t p = 0; p < curve.pins.size(); ++p) {  // ends, corners, prescribed, meetings
    double best = std::numeric_limits<double>::infinity();
    for (int v : r.nodes) best = std::min(best, (mesh.xy(v) - curve.pins[p].x).norm());
    EXPECT_LT(best, 1e-9) << name << ": pin " << p << " of curve '" << r.id << "' is not a node";
  }
  // Recount the chain: consecutive nodes joined by an edge that follows the curve.
  const size_t n = r.nodes.size(), links = curve.closed ? n : n - 1;
  for (size_t i = 0; i < links; ++i) {
    const int a = r.nodes[i], b = r.nodes[(i + 1) % n];
    EXPECT_TRUE(topo.has_edge(a, b)) << name << ": nodes " << a << ", " << b << " of curve '"
                                     << r.id << "' are not joined by an edge";
    const Vec2 mid = 0.5 * (mesh.xy(a) + mesh.xy(b));
    EXPECT_LE(distance_to_curve(curve, mid), 0.25 * (mesh.xy(a) - mesh.xy(b)).norm())
        << name << ": edge " << a << "-" << b << " strays from curve '" << r.id << "'";
  }
}

}  // namespace

Figures expect_aligned(const std::string& name, const Mesh& input, const Aligner& aligner,
                       const AlignReport& report) {
  Figures fig;
  EXPECT_EQ(report.status, AlignStatus::Aligned) << name << ": " << report.message;
  const Mesh out = aligner.current_mesh();
  const AlignmentState& state = aligner.state();

  // Topology unchanged, nothing inverted (recounted, not taken from the report).
  EXPECT_EQ(out.num_nodes(), input.num_nodes()) << name;
  EXPECT_TRUE(out.triangles == input.triangles) << name << ": triangles changed";
  const std::vector<double> q = triangle_qualities(out);
  const QualitySummary qs = summarize_quality(q);
  EXPECT_EQ(qs.inverted, 0) << name << ": inverted triangles, min quality " << qs.min;
  EXPECT_EQ(report.quality_after.inverted, 0) << name;
  EXPECT_NEAR(report.quality_after.min, qs.min, 1e-12) << name;

  // Boundary nodes stay on the reference boundary, and where they were
  // unless they slide (off by default) or take a curve's place on it.
  const Topology topo = build_topology(input);
  const Boundary& boundary = aligner.impl().ref.boundary;
  for (int v = 0; v < input.num_nodes(); ++v) {
    if (!topo.is_boundary_node[v]) continue;
    const double size = aligner.impl().ref.node_size[v];
    EXPECT_LE(boundary.nearest(out.xy(v)).distance, 1e-9 * size)
        << name << ": boundary node " << v << " is off the boundary";
    if (!aligner.options().slide_boundary && state.role[v] != NodeRole::Pinned) {
      EXPECT_TRUE(out.nodes[v] == input.nodes[v]) << name << ": boundary node " << v << " moved";
    }
  }

  // Every node with a curve role sits on its spline at its recorded place.
  EXPECT_EQ(state.curves.size(), report.curves.size()) << name;
  int on_curve = 0;
  for (int v = 0; v < out.num_nodes(); ++v) {
    if (!is_curve_role(state.role[v])) continue;
    ++on_curve;
    const CurvePlace& p = state.place[v];
    if (p.curve < 0 || p.curve >= static_cast<int>(state.curves.size()) || p.segment < 0 ||
        p.segment >= state.curves[p.curve].num_segments()) {
      ADD_FAILURE() << name << ": node " << v << " has no valid curve place (curve " << p.curve
                    << ", segment " << p.segment << ")";
      continue;
    }
    const Curve& c = state.curves[p.curve];
    const double tol = curve_tolerance(aligner.impl().ref, v);
    EXPECT_LT((c.segments[p.segment].eval(p.t) - out.xy(v)).norm(), tol)
        << name << ": node " << v << " is off curve '" << c.id << "' at its place";
    EXPECT_LT(distance_to_curve(c, out.xy(v)), tol) << name << ": node " << v;
  }

  fig.min_coverage = report.curves.empty() ? 0.0 : 1.0;
  for (size_t c = 0; c < report.curves.size() && c < state.curves.size(); ++c) {
    expect_curve_interpolated(name, state.curves[c], report.curves[c], out, aligner.impl().ref);
    fig.min_coverage = std::min(fig.min_coverage, report.curves[c].coverage);
  }
  fig.min_quality = qs.min;
  fig.mean_quality = qs.mean;
  fig.iterations = report.iterations;
  fig.on_curve = on_curve;
  fig.ms = report.seconds * 1e3;
  std::printf(
      "[ figures  ] %-28s coverage %.4f  min q %.3f  mean q %.3f  iterations %d  "
      "on-curve nodes %d  forced %d  %.1f ms\n",
      name.c_str(), fig.min_coverage, fig.min_quality, fig.mean_quality, fig.iterations,
      fig.on_curve, report.forced_projections, fig.ms);
  return fig;
}

Figures align_and_check(const std::string& name, const Mesh& mesh,
                        const std::vector<CurveSpec>& curves, AlignOptions options) {
  Aligner aligner(mesh, options);
  const AlignReport r = aligner.align(curves);
  return expect_aligned(name, mesh, aligner, r);
}

CurveSpec circle(const std::string& id, const Vec2& centre, double radius, int n, double phase) {
  CurveSpec c;
  c.id = id;
  c.closed = true;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2 * pi * i / n;
    c.points.push_back(centre + radius * Vec2(std::cos(a), std::sin(a)));
  }
  return c;
}

CurveSpec open_curve(const std::string& id, std::vector<Vec2> points) {
  CurveSpec c;
  c.id = id;
  c.points = std::move(points);
  return c;
}

Mesh jittered_grid(int nx, int ny, double fraction, unsigned seed) {
  Mesh m = triangulated_grid(nx, ny, 0.0, 1.0, 0.0, 1.0 * ny / nx);
  const double h = 1.0 / nx;
  std::mt19937 gen(seed);
  for (int j = 1; j < ny; ++j) {
    for (int i = 1; i < nx; ++i) {
      Vec3& p = m.nodes[j * (nx + 1) + i];
      p.x() += fraction * h * symmetric_unit(gen);
      p.y() += fraction * h * symmetric_unit(gen);
    }
  }
  return m;
}

Mesh alternating_grid(int nx, int ny) {
  Mesh m = triangulated_grid(nx, ny, 0.0, 1.0, 0.0, 1.0 * ny / nx);
  m.triangles.clear();
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if ((i + j) % 2 == 0) {
        m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      } else {
        m.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        m.triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  }
  return m;
}

std::filesystem::path make_temp_dir(const std::string& prefix) {
  std::string tmpl = (std::filesystem::temp_directory_path() / (prefix + "XXXXXX")).string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed for " + tmpl);
  return tmpl;
}

std::string ralign_binary() { return std::string(RALIGN_BINARY_DIR) + "/core/cli/ralign"; }

std::string quote(const std::filesystem::path& p) {
  std::string s = "'";
  for (char c : p.string()) s += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return s + "'";
}

RunResult run_ralign(const std::string& args, const std::filesystem::path& dir) {
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = "cd " + quote(dir) + " && " + quote(ralign_binary()) + " " + args +
                          " > " + quote(out) + " 2> " + quote(err);
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

}  // namespace ralign::e2e
