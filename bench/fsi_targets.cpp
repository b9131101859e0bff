// The figures of the FSI-grade mesh motion issue, each under the options
// (smoothing local|global, target ideal|reference, chain projected|reference):
//   tmop_circle  MFEM TMOP's curve-fitting case: a 64 x 64 grid of right
//                triangles on the unit square (8,192 triangles), a closed
//                circle of radius 0.25 at (0.5, 0.5) through 24 points;
//                cold alignment, boundary fixed or sliding. min_q / mean_q.
//   pitching     the pitching NACA0012 stream (0 -> 30 -> 0 degrees, one a
//                step; shared/bench/naca0012/{grid.msh,pitching.jsonl}, else
//                the in-memory grid and profile), warm steps: motion ratio
//                (largest node move / largest curve move) max and median,
//                cycle drift (largest move between the 0-degree meshes at
//                the start and at the end, in mean reference edge lengths;
//                nodes farther than a quarter of it), worst min quality,
//                mean compute time a step; and the mesh's acceleration
//                (largest |x(k+1) - 2 x(k) + x(k-1)| of a node over the
//                curves' largest move in the step) max and median: not a
//                target, but what an ALE solver feels as the mesh velocity's
//                jumps (a rigid or harmonic motion: about 0 but at the
//                turn, where the curves' own is 2).
//   graded       the boundary-layer channel (ralign::graded_channel) with a
//                circle moved through it: mean |log(area / reference area)|
//                over triangles farther than 0.15 from the circle.
// One thread. Shared files: RALIGN_SHARED_DIR, else ../shared.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "ralign/aligner.hpp"
#include "ralign/allocator.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/io/curve_json.hpp"
#include "ralign/io/mesh_io.hpp"

namespace {

using ralign::AlignOptions;

ralign::CurveSpec circle(double cx, double cy, double r, int points) {
  ralign::CurveSpec c;
  c.id = "circle";
  c.closed = true;
  for (int k = 0; k < points; ++k)
    c.points.emplace_back(cx + r * std::cos(2 * M_PI * k / points),
                          cy + r * std::sin(2 * M_PI * k / points));
  return c;
}

AlignOptions options(ralign::Smoothing smoothing, ralign::Target target, ralign::Chain chain,
                     bool slide) {
  AlignOptions o;
  o.smoothing = smoothing;
  o.target = target;
  o.chain = chain;
  o.slide_boundary = slide;
  return o;
}

void tmop_circle(benchmark::State& state, AlignOptions o) {
  // The aligner is a session's: built once (with relax_reference, the
  // relaxation is its set-up), then every solve is timed.
  const auto t0 = std::chrono::steady_clock::now();
  ralign::Aligner aligner(ralign::triangulated_grid(64, 64, 0, 1, 0, 1), o);
  state.counters["setup_ms"] =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<ralign::CurveSpec> curves = {circle(0.5, 0.5, 0.25, 24)};
  ralign::AlignReport last;
  for (auto _ : state) {
    ralign::Alignment a = aligner.solve(curves, ralign::Start::Cold);
    benchmark::DoNotOptimize(a.state.positions.data());
    last = std::move(a.report);
  }
  double coverage = 1;
  for (const auto& c : last.curves) coverage = std::min(coverage, c.coverage);
  state.counters["coverage"] = coverage;
  state.counters["min_q"] = last.quality_after.min;
  state.counters["mean_q"] = last.quality_after.mean;
  state.counters["inverted"] = last.quality_after.inverted;
  state.counters["compute_ms"] = 1e3 * last.seconds;
}

struct Stream {
  ralign::Mesh mesh;
  std::vector<std::vector<ralign::CurveSpec>> frames;
};

const Stream& pitching_stream() {
  static const Stream s = [] {
    const char* env = std::getenv("RALIGN_SHARED_DIR");
    const std::filesystem::path dir =
        std::filesystem::path(env ? env : "../shared") / "bench" / "naca0012";
    Stream out;
    if (std::filesystem::exists(dir / "pitching.jsonl") &&
        std::filesystem::exists(dir / "grid.msh")) {
      out.mesh = ralign::io::read_mesh((dir / "grid.msh").string()).mesh;
      for (auto& d : ralign::io::read_curve_stream((dir / "pitching.jsonl").string()))
        out.frames.push_back(std::move(d.curves));
    } else {
      out.mesh = ralign::naca0012_grid();
      for (int step = 0; step <= 60; ++step)
        out.frames.push_back({ralign::naca0012_curve(step <= 30 ? step : 60 - step, true)});
    }
    return out;
  }();
  return s;
}

double mean_edge_length(const ralign::Mesh& m) {
  double sum = 0;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) sum += (m.xy(t[k]) - m.xy(t[(k + 1) % 3])).norm();
  return sum / (3.0 * m.num_triangles());
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The largest second difference of a node's position over three steps: a
// mesh that moves smoothly changes its velocity little from step to step;
// one whose hand-overs push nodes back and forth does not.
double largest_acceleration(const std::vector<ralign::Vec3>& a, const std::vector<ralign::Vec3>& b,
                            const std::vector<ralign::Vec3>& c) {
  double m = 0;
  for (size_t v = 0; v < a.size(); ++v) m = std::max(m, (c[v] - 2 * b[v] + a[v]).norm());
  return m;
}

// The whole stream once per iteration: align frame 0, advance through the rest.
void pitching(benchmark::State& state, AlignOptions o) {
  const Stream& s = pitching_stream();
  const double h = mean_edge_length(s.mesh);
  std::vector<double> ratios, accels;
  double worst = 1, seconds = 0, drift = 0;
  int steps = 0, failed = 0, fallbacks = 0, drifted = 0;
  for (auto _ : state) {
    ralign::Aligner aligner(s.mesh, o);
    aligner.align(s.frames[0]);
    const std::vector<ralign::Vec3> start = aligner.state().positions;
    std::vector<ralign::Vec3> before = start, before_that;
    ratios.clear();
    accels.clear();
    worst = aligner.state().quality.min;
    for (size_t k = 1; k < s.frames.size(); ++k) {
      const ralign::AlignReport r = aligner.advance(s.frames[k]);
      worst = std::min(worst, r.quality_after.min);
      ratios.push_back(r.motion_ratio);
      const std::vector<ralign::Vec3>& now = aligner.state().positions;
      if (!before_that.empty() && r.largest_curve_move > 0)
        accels.push_back(largest_acceleration(before_that, before, now) / r.largest_curve_move);
      before_that = std::move(before);
      before = now;
      seconds += r.seconds;
      failed += r.status != ralign::AlignStatus::Aligned;
      fallbacks += r.fell_back_to_cold;
      ++steps;
    }
    const auto& end = aligner.state().positions;
    drift = 0;
    drifted = 0;
    for (size_t v = 0; v < start.size(); ++v) {
      const double d = (end[v] - start[v]).norm() / h;
      drift = std::max(drift, d);
      drifted += d > 0.25;
    }
  }
  state.counters["ratio_max"] = *std::max_element(ratios.begin(), ratios.end());
  state.counters["ratio_median"] = median(ratios);
  state.counters["accel_max"] =
      accels.empty() ? 0 : *std::max_element(accels.begin(), accels.end());
  state.counters["accel_median"] = median(accels);
  state.counters["drift_h"] = drift;
  state.counters["drifted_nodes"] = drifted;
  state.counters["worst_min_q"] = worst;
  state.counters["step_ms"] = 1e3 * seconds / std::max(steps, 1);
  state.counters["not_aligned"] = failed;
  state.counters["fallbacks"] = fallbacks;
}

// Mean |log(area / reference area)| over the triangles whose centroid is
// farther than `away` from the circle (centre c, radius r).
double grading_change(const ralign::Mesh& ref, const std::vector<ralign::Vec3>& x,
                      const ralign::Vec2& c, double r, double away) {
  double sum = 0;
  int count = 0;
  for (const auto& t : ref.triangles) {
    const ralign::Vec2 a = ref.xy(t[0]), b = ref.xy(t[1]), d = ref.xy(t[2]);
    if (std::abs(((a + b + d) / 3 - c).norm() - r) <= away) continue;
    const ralign::Vec2 p = x[t[0]].head<2>(), q = x[t[1]].head<2>(), w = x[t[2]].head<2>();
    const auto area = [](ralign::Vec2 u, ralign::Vec2 v, ralign::Vec2 z) {
      return 0.5 * ((v - u).x() * (z - u).y() - (v - u).y() * (z - u).x());
    };
    sum += std::abs(std::log(area(p, q, w) / area(a, b, d)));
    ++count;
  }
  return sum / std::max(count, 1);
}

// The circle (radius 0.12) moved from x = 0.7 to 1.3 at height 0.4 in 30
// warm steps; the figure is the worst over the steps.
void graded(benchmark::State& state, AlignOptions o) {
  const ralign::Mesh mesh = ralign::graded_channel();
  double worst_change = 0, worst_q = 1;
  int failed = 0;
  for (auto _ : state) {
    ralign::Aligner aligner(mesh, o);
    worst_change = 0;
    worst_q = 1;
    for (int k = 0; k <= 30; ++k) {
      const ralign::Vec2 c(0.7 + 0.02 * k, 0.4);
      const ralign::AlignReport r = k == 0 ? aligner.align({circle(c.x(), c.y(), 0.12, 24)})
                                           : aligner.advance({circle(c.x(), c.y(), 0.12, 24)});
      failed += r.status != ralign::AlignStatus::Aligned;
      worst_q = std::min(worst_q, r.quality_after.min);
      worst_change =
          std::max(worst_change, grading_change(mesh, aligner.state().positions, c, 0.12, 0.15));
    }
  }
  state.counters["grading_change"] = worst_change;
  state.counters["worst_min_q"] = worst_q;
  state.counters["not_aligned"] = failed;
}

AlignOptions relaxed(ralign::Smoothing smoothing, ralign::Chain chain) {
  AlignOptions o = options(smoothing, ralign::Target::Ideal, chain, false);
  o.relax_reference = true;
  return o;
}

void register_all() {
  using ralign::Chain;
  using ralign::Smoothing;
  using ralign::Target;
  for (const bool slide : {false, true})
    for (const Chain ch : {Chain::Projected, Chain::Reference})
      for (const Smoothing sm : {Smoothing::Local, Smoothing::Global}) {
        const std::string name = std::string("tmop_circle/") + (slide ? "sliding" : "fixed") +
                                 (ch == Chain::Reference ? "/chain_reference" : "") +
                                 (sm == Smoothing::Global ? "/global" : "/local");
        AlignOptions o = options(sm, Target::Ideal, ch, slide);
        benchmark::RegisterBenchmark(name.c_str(), tmop_circle, o)->Unit(benchmark::kMillisecond);
        // |K'eta|_n, n > 1: the worst triangles weigh more.
        for (const int n : {2, 4}) {
          o.n = n;
          benchmark::RegisterBenchmark((name + "/n" + std::to_string(n)).c_str(), tmop_circle, o)
              ->Unit(benchmark::kMillisecond);
        }
      }
  // From the reference relaxed once per aligner (relax_reference).
  for (const bool slide : {false, true})
    for (const Chain ch : {Chain::Projected, Chain::Reference})
      for (const int n : {1, 2, 4}) {
        AlignOptions o = options(Smoothing::Global, Target::Ideal, ch, slide);
        o.n = n;
        o.relax_reference = true;
        const std::string name = std::string("tmop_circle/") + (slide ? "sliding" : "fixed") +
                                 (ch == Chain::Reference ? "/chain_reference" : "") + "/global/n" +
                                 std::to_string(n) + "/relaxed";
        benchmark::RegisterBenchmark(name.c_str(), tmop_circle, o)->Unit(benchmark::kMillisecond);
      }
  {  // CG's coarse level (Tuning::Global::coarse_cells) against the diagonal alone
    AlignOptions o = options(Smoothing::Global, Target::Ideal, Chain::Reference, true);
    o.n = 4;
    o.tuning.global.coarse_cells = 0;
    benchmark::RegisterBenchmark("tmop_circle/sliding/chain_reference/global/n4/diagonal_cg",
                                 tmop_circle, o)
        ->Unit(benchmark::kMillisecond);
  }
  const struct {
    const char* name;
    AlignOptions o;
  } streams[] = {
      {"pitching/default", options(Smoothing::Local, Target::Ideal, Chain::Projected, false)},
      {"pitching/global", options(Smoothing::Global, Target::Ideal, Chain::Projected, false)},
      {"pitching/chain_reference",
       options(Smoothing::Local, Target::Ideal, Chain::Reference, false)},
      {"pitching/global/relaxed", relaxed(Smoothing::Global, Chain::Projected)},
      {"pitching/chain_reference/relaxed", relaxed(Smoothing::Local, Chain::Reference)},
  };
  for (const auto& s : streams)
    benchmark::RegisterBenchmark(s.name, pitching, s.o)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  // The free nodes' speed limit (Tuning::Warm::speed_limit), in multiples
  // of the step's largest curve move.
  // With it, the quality guard (Tuning::quality_guard; 0.85 by default)
  // trades the largest jump, a cold fallback's, for the worst quality.
  const std::pair<double, double> limit_and_guard[] = {
      {1.0, 0.85}, {1.5, 0.85}, {1.5, 0.8}, {1.5, 0.0}};
  for (const auto& [limit, guard] : limit_and_guard) {
    AlignOptions o = options(Smoothing::Local, Target::Ideal, Chain::Projected, false);
    o.tuning.warm.speed_limit = limit;
    o.tuning.quality_guard = guard;
    std::string name = "pitching/default/speed_limit_" + std::to_string(limit).substr(0, 3);
    if (guard != 0.85) name += "/quality_guard_" + std::to_string(guard).substr(0, 3);
    benchmark::RegisterBenchmark(name.c_str(), pitching, o)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
  // Reference chains' pull on the node about to take (or that has just
  // left) the trailing edge's corner (Tuning::Chains::pin_pull; 2 by
  // default): the largest hand-over jump against the corner's quality.
  for (const double pin_pull : {0.0, 1.0, 3.0, 4.0, 8.0}) {
    AlignOptions o = options(Smoothing::Local, Target::Ideal, Chain::Reference, false);
    o.tuning.chains.pin_pull = pin_pull;
    const std::string name =
        "pitching/chain_reference/pin_pull_" + std::to_string(static_cast<int>(pin_pull));
    benchmark::RegisterBenchmark(name.c_str(), pitching, o)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
  for (const Target t : {Target::Ideal, Target::Reference})
    for (const Smoothing sm : {Smoothing::Local, Smoothing::Global}) {
      const std::string name = std::string("graded/") +
                               (t == Target::Reference ? "reference" : "ideal") +
                               (sm == Smoothing::Global ? "/global" : "/local");
      benchmark::RegisterBenchmark(name.c_str(), graded, options(sm, t, Chain::Projected, false))
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
    }
}

}  // namespace

// As ralign-server does: without it each solve faults in its Hessian,
// pattern and coarse level afresh (on this machine 40 % of a TMOP solve).
int main(int argc, char** argv) {
  ralign::keep_step_buffers_on_heap();
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
