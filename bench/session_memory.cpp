// The memory estimate behind --max-memory-mb (server/memory_estimate.hpp)
// against the resident memory of the real server. One session on an n x n
// grid (V = (n+1)^2 nodes, 2 n^2 triangles), with a state directory: a
// cold step, then 20 warm steps of a circle moving across it, each
// converged (so each is written to the database), and a GetMesh; then the
// session is closed.
//   session/n   n = 100, 300, 700
// Counters, in MiB: estimate (what admission counts), rss (VmRSS after the
// steps minus VmRSS before the session), hwm (the peak, VmHWM, minus the
// same), released (how much VmRSS fell once the session closed, which
// gives its memory back with malloc_trim), and rss/estimate.
#include <benchmark/benchmark.h>

#include <cmath>

#include "bench_server.hpp"
#include "memory_estimate.hpp"
#include "ralign/client.hpp"
#include "ralign/demo_cases.hpp"

namespace {

ralign::CurveSpec circle_at(int step) {
  ralign::CurveSpec c;
  c.id = "circle";
  c.closed = true;
  const double cx = 0.4 + 0.005 * step, cy = 0.5, r = 0.2;
  for (int k = 0; k < 48; ++k)
    c.points.emplace_back(cx + r * std::cos(2 * M_PI * k / 48),
                          cy + r * std::sin(2 * M_PI * k / 48));
  return c;
}

void session(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ralign::Mesh mesh = ralign::triangulated_grid(n, n, 0, 1, 0, 1);
  ralign::bench::TempDir dir;
  ralign::bench::Server server({"--state-dir", dir.path()});
  const double rss0 = server.status_mib("VmRSS"), hwm0 = server.status_mib("VmHWM");
  double rss = 0, hwm = 0, released = 0;
  int failed = 0;
  for (auto _ : state) {
    ralign::ClientOptions options;
    options.server = server.address();
    ralign::Client client(options);
    client.open(mesh);
    for (int step = 0; step <= 20; ++step) {
      failed += !client.advance({circle_at(step)}, step, 0, true).aligned();
    }
    client.current_mesh();
    rss = server.status_mib("VmRSS") - rss0;
    hwm = server.status_mib("VmHWM") - hwm0;
    const double before_close = server.status_mib("VmRSS");
    client.close();
    released = before_close - server.status_mib("VmRSS");
  }
  const double estimate =
      ralign::server::estimate_session_bytes(mesh.num_nodes(), mesh.num_triangles()) / 1048576.0;
  state.counters["nodes"] = mesh.num_nodes();
  state.counters["estimate_MiB"] = estimate;
  state.counters["rss_MiB"] = rss;
  state.counters["hwm_MiB"] = hwm;
  state.counters["released_MiB"] = released;
  state.counters["rss/estimate"] = rss / estimate;
  state.counters["hwm/estimate"] = hwm / estimate;
  state.counters["not_aligned"] = failed;
}

}  // namespace

BENCHMARK(session)->Arg(100)->Arg(300)->Arg(700)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_MAIN();
