// Many Track streams against one server (or a proxy), as coupled solvers
// load it: the figures of issue 28's throughput and backpressure targets.
//
//   ralign_bench_track_load [--streams 64] [--seconds 60] [--open-loop]
//                           [--server ADDR | -- server flags...]
//
// Each stream opens a session on the NACA0012 grid (8,364 triangles) and
// sends the pitching frames (a degree a step, 0 -> 30 -> 0, over and over),
// each the converged iteration of its own window, so every step is
// committed and stored. Closed loop: a frame is sent after the previous
// answer, as a coupled solver does. Open loop (--open-loop): a writer sends
// frames as fast as the stream takes them while a reader reads the answers
// (a producer faster than the server); after --seconds the writer stops
// and the reader takes every answer left.
//
// Without --server it starts ralign-server itself on 127.0.0.1 with a state
// directory of its own (the default SQLite store) and the flags after
// "--", and reads its VmRSS and VmHWM before and after. Prints steps, steps
// a second, errors, answers out of order, the slowest stream's last answer
// after the writers stopped, the step latency (closed loop), and the
// server's memory.
#include <grpcpp/grpcpp.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "bench_server.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/v1/ralign.grpc.pb.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace ralign;

struct Args {
  int streams = 64;
  double seconds = 60;
  bool open_loop = false;
  std::string server;
  std::vector<std::string> server_flags;
};

v1::CurveSet to_proto(const CurveSpec& c) {
  v1::CurveSet set;
  v1::Curve* pc = set.add_curves();
  pc->set_id(c.id);
  pc->set_closed(c.closed);
  for (const Vec2& p : c.points) {
    pc->add_xy(p.x());
    pc->add_xy(p.y());
  }
  pc->mutable_corners()->Add(c.corners.begin(), c.corners.end());
  pc->mutable_prescribed()->Add(c.prescribed.begin(), c.prescribed.end());
  return set;
}

// The 60 frames of the pitching motion, repeated.
std::vector<v1::CurveSet> pitching_frames() {
  std::vector<v1::CurveSet> f;
  for (int k = 0; k < 60; ++k) f.push_back(to_proto(naca0012_curve(k <= 30 ? k : 60 - k, true)));
  return f;
}

v1::CreateSessionRequest grid_request() {
  const Mesh m = naca0012_grid();
  v1::CreateSessionRequest r;
  for (const Vec3& p : m.nodes) {
    r.mutable_mesh()->add_node_xyz(p.x());
    r.mutable_mesh()->add_node_xyz(p.y());
    r.mutable_mesh()->add_node_xyz(p.z());
  }
  for (const Triangle& t : m.triangles)
    r.mutable_mesh()->mutable_triangles()->Add(t.begin(), t.end());
  return r;
}

struct StreamResult {
  long steps = 0, errors = 0, out_of_order = 0;
  double drain_seconds = 0;       // open loop: from the writers' stop to the last answer
  std::vector<double> latencies;  // closed loop
  std::string failure;
};

v1::Frame frame_for(const std::string& session, long window, const v1::CurveSet& curves) {
  v1::Frame f;
  f.set_session_id(session);
  f.set_window(window);
  f.set_converged(true);
  *f.mutable_curves() = curves;
  return f;
}

void run_stream(v1::AlignmentService::Stub& stub, const v1::CreateSessionRequest& grid,
                const std::vector<v1::CurveSet>& frames, const Args& a, Clock::time_point stop,
                int index, StreamResult& out) {
  v1::CreateSessionResponse created;
  {
    grpc::ClientContext ctx;
    ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(60));
    const grpc::Status s = stub.CreateSession(&ctx, grid, &created);
    if (!s.ok()) {
      out.failure = "CreateSession: " + s.error_message();
      return;
    }
  }
  const std::string id = created.session_id();
  grpc::ClientContext ctx;
  // Every answer within 180 s of the stream's start, as the runs.
  ctx.set_deadline(std::chrono::system_clock::now() +
                   std::chrono::seconds(static_cast<long>(a.seconds) + 180));
  ctx.AddMetadata("x-ralign-session", id);
  auto stream = stub.Track(&ctx);
  const int phase = index % 60;
  const auto check = [&](const v1::StepResult& r, long expected_window) {
    if (r.window() != expected_window) ++out.out_of_order;
    if (r.status() != v1::StepResult::ALIGNED) ++out.errors;
    ++out.steps;
  };
  if (!a.open_loop) {
    for (long w = 0; Clock::now() < stop; ++w) {
      const auto t0 = Clock::now();
      if (!stream->Write(frame_for(id, w, frames[(phase + w) % 60]))) break;
      v1::StepResult r;
      if (!stream->Read(&r)) break;
      out.latencies.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
      check(r, w);
    }
    stream->WritesDone();
  } else {
    std::atomic<long> written{0};
    std::thread writer([&] {
      for (long w = 0; Clock::now() < stop; ++w) {
        if (!stream->Write(frame_for(id, w, frames[(phase + w) % 60]))) break;
        ++written;
      }
      stream->WritesDone();
    });
    v1::StepResult r;
    for (long w = 0; stream->Read(&r); ++w) check(r, w);
    writer.join();
    out.drain_seconds = std::chrono::duration<double>(Clock::now() - stop).count();
    if (out.steps < written) out.errors += written - out.steps;
  }
  const grpc::Status s = stream->Finish();
  if (!s.ok()) {
    out.failure = "Track: " + std::to_string(s.error_code()) + " " + s.error_message();
    ++out.errors;
  }
  grpc::ClientContext close_ctx;
  close_ctx.AddMetadata("x-ralign-session", id);
  v1::CloseSessionRequest close;
  close.set_session_id(id);
  v1::CloseSessionResponse closed;
  stub.CloseSession(&close_ctx, close, &closed);
}

double load_average() {
  double l = 0;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &l) != 1) l = 0;
    std::fclose(f);
  }
  return l;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * v.size()))];
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--streams" && i + 1 < argc) {
      a.streams = std::stoi(argv[++i]);
    } else if (s == "--seconds" && i + 1 < argc) {
      a.seconds = std::stod(argv[++i]);
    } else if (s == "--open-loop") {
      a.open_loop = true;
    } else if (s == "--server" && i + 1 < argc) {
      a.server = argv[++i];
    } else if (s == "--") {
      a.server_flags.assign(argv + i + 1, argv + argc);
      break;
    } else {
      std::fprintf(
          stderr,
          "usage: %s [--streams N] [--seconds S] [--open-loop] [--server ADDR | -- server flags]\n",
          argv[0]);
      std::exit(2);
    }
  }
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  std::unique_ptr<bench::TempDir> state;
  std::unique_ptr<bench::Server> server;
  std::string address = a.server;
  if (address.empty()) {
    state = std::make_unique<bench::TempDir>();
    // The default store, SQLite in a state directory; --state-dir '' or
    // --state-url after "--" take its place.
    std::vector<std::string> flags = {"--max-sessions", "0"};
    const bool store = std::find_if(a.server_flags.begin(), a.server_flags.end(), [](auto& f) {
                         return f == "--state-dir" || f == "--state-url";
                       }) != a.server_flags.end();
    if (!store) flags.insert(flags.end(), {"--state-dir", state->path()});
    flags.insert(flags.end(), a.server_flags.begin(), a.server_flags.end());
    server = std::make_unique<bench::Server>(flags);
    address = server->address();
  }
  const double rss0 = server ? server->status_mib("VmRSS") : -1;
  const double cpu0 = server ? server->cpu_seconds() : 0;
  rusage self0{};
  getrusage(RUSAGE_SELF, &self0);
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(64 << 20);
  // Streams spread over a few connections, as separate solvers would be.
  std::vector<std::unique_ptr<v1::AlignmentService::Stub>> stubs;
  for (int c = 0; c < 8; ++c) {
    args.SetInt("ralign.bench.connection", c);  // distinct arguments: distinct connections
    stubs.push_back(v1::AlignmentService::NewStub(
        grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args)));
  }
  const auto grid = grid_request();
  const auto frames = pitching_frames();
  std::vector<StreamResult> results(a.streams);
  const auto start = Clock::now();
  const auto stop =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(a.seconds));
  std::vector<std::thread> threads;
  for (int s = 0; s < a.streams; ++s) {
    threads.emplace_back(
        [&, s] { run_stream(*stubs[s % stubs.size()], grid, frames, a, stop, s, results[s]); });
  }
  double peak_rss = 0;
  while (Clock::now() < stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    if (server) peak_rss = std::max(peak_rss, server->status_mib("VmRSS"));
  }
  const double rss_at_stop = server ? server->status_mib("VmRSS") : -1;
  for (auto& t : threads) t.join();
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  const double server_cpu = server ? server->cpu_seconds() - cpu0 : 0;
  rusage self1{};
  getrusage(RUSAGE_SELF, &self1);
  const auto secs = [](const timeval& t) { return t.tv_sec + 1e-6 * t.tv_usec; };
  const double client_cpu =
      secs(self1.ru_utime) + secs(self1.ru_stime) - secs(self0.ru_utime) - secs(self0.ru_stime);

  long steps = 0, errors = 0, disorder = 0, failed = 0;
  double drain = 0;
  std::vector<double> latencies;
  for (const auto& r : results) {
    steps += r.steps;
    errors += r.errors;
    disorder += r.out_of_order;
    drain = std::max(drain, r.drain_seconds);
    latencies.insert(latencies.end(), r.latencies.begin(), r.latencies.end());
    if (!r.failure.empty()) {
      if (failed++ < 3) std::fprintf(stderr, "stream: %s\n", r.failure.c_str());
    }
  }
  std::printf(
      "%s, %d streams, %.0f s%s: %ld steps, %.0f steps/s, %ld errors, %ld out of order, "
      "%ld streams failed\n",
      a.open_loop ? "open loop" : "closed loop", a.streams, a.seconds,
      a.server.empty() ? "" : (" via " + a.server).c_str(), steps,
      steps / (a.open_loop ? elapsed : a.seconds), errors, disorder, failed);
  if (!a.open_loop) {
    std::printf("  step round trip: median %.2f ms, p90 %.2f ms, p99 %.2f ms\n",
                1e3 * percentile(latencies, 0.5), 1e3 * percentile(latencies, 0.9),
                1e3 * percentile(latencies, 0.99));
  } else {
    std::printf("  last answer %.1f s after the writers stopped (%.0f s in all)\n", drain, elapsed);
  }
  // CPU time a step, which the machine's other load does not change much:
  // what steps a second two idle cores would allow.
  std::printf("  CPU a step: server %.2f ms, this client %.2f ms (load average %.1f)\n",
              steps ? 1e3 * server_cpu / steps : 0, steps ? 1e3 * client_cpu / steps : 0,
              load_average());
  if (server) {
    std::printf(
        "  server VmRSS %.0f MiB before, %.0f MiB at the end of the load (peak seen %.0f), "
        "VmHWM %.0f MiB\n",
        rss0, rss_at_stop, peak_rss, server->status_mib("VmHWM"));
  }
  return failed == 0 && errors == 0 ? 0 : 1;
}
