// One time step through the service over loopback, as a solver sees it:
// ralign::Client::advance() against a real ralign-server on 127.0.0.1,
// pitching NACA0012 frames (sharp trailing edge, one degree a step) on the
// 8,364-triangle grid. Counters: the server's compute time per step, so that
// time minus compute is the protocol's share (messages, dense arrays).
#include <benchmark/benchmark.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "ralign/client.hpp"
#include "ralign/demo_cases.hpp"

namespace {

// ralign-server on a free loopback port, stopped at exit.
struct Server {
  pid_t pid = -1;
  std::string address;
  Server() {
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe");
    pid = fork();
    if (pid == 0) {
      dup2(out[1], 1);
      execl(RALIGN_SERVER, RALIGN_SERVER, "--listen", "127.0.0.1:0", "--log-level", "warn",
            static_cast<char*>(nullptr));
      _exit(127);
    }
    close(out[1]);
    FILE* f = fdopen(out[0], "r");
    char line[256] = {0};
    if (!fgets(line, sizeof line, f)) throw std::runtime_error("ralign-server did not start");
    address = std::string(line).substr(std::string(line).rfind(' ') + 1);
    address.erase(address.find_last_not_of("\r\n") + 1);
  }
  ~Server() {
    kill(pid, SIGTERM);
    waitpid(pid, nullptr, 0);
  }
};

void round_trip(benchmark::State& state) {
  Server server;
  ralign::ClientOptions options;
  options.server = server.address;
  ralign::Client client(options);
  client.open(ralign::naca0012_grid());
  std::vector<std::vector<ralign::CurveSpec>> frames;
  for (int step = 0; step <= 60; ++step)
    frames.push_back({ralign::naca0012_curve(step <= 30 ? step : 60 - step, true)});
  client.advance(frames[0]);
  size_t k = 1;
  double compute = 0;
  int steps = 0, failed = 0;
  for (auto _ : state) {
    const ralign::Step s = client.advance(frames[k]);
    compute += s.report.seconds;
    failed += !s.aligned();
    ++steps;
    k = k + 1 < frames.size() ? k + 1 : 1;
  }
  state.counters["compute_ms"] = 1e3 * compute / steps;
  state.counters["not_aligned"] = failed;
}

}  // namespace

BENCHMARK(round_trip)->Unit(benchmark::kMillisecond)->Iterations(240);
BENCHMARK_MAIN();
