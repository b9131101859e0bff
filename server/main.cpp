// ralign-server: serves ralign.v1.AlignmentService, the standard health
// service and server reflection.
//
//   ralign-server --listen 127.0.0.1:0   # prints "listening on 127.0.0.1:PORT"
//
// Sessions are kept in an SQLite database in --state-dir (session_db.hpp)
// and restored on start, before the server listens. SIGTERM or SIGINT shuts
// it down gracefully: it refuses new steps, lets the steps in flight finish
// and send their results (waiting up to --shutdown-grace seconds, then
// cancelling the calls, which stops their solves at the next sweep), ends
// the streams and exits 0.
//
// Security (security.hpp): --tls-cert/--tls-key serve TLS, --tls-client-ca
// requires client certificates signed by that CA; --token-file (or
// $RALIGN_TOKEN) requires "authorization: Bearer <token>" on every
// AlignmentService call; --health-listen adds a plaintext port for probes,
// on which TLS servers answer health checks only.
//
// Scaled out (pg_store.hpp): --state-url postgresql://... keeps the sessions
// in PostgreSQL, shared by every replica; a replica serves the sessions it
// is called for, taking over those another held. --metrics-listen serves
// Prometheus metrics and an HTTP health check (metrics_http.hpp).
#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "memory_estimate.hpp"
#include "metrics.hpp"
#include "metrics_http.hpp"
#include "pg_store.hpp"
#include "ralign/allocator.hpp"
#include "security.hpp"
#include "service.hpp"
#include "session_db.hpp"
#include "session_store.hpp"
#include "timed_store.hpp"

namespace {

struct Config {
  std::string listen = "127.0.0.1:50051";
  std::string log_level = "info";
  std::string state_dir;
  std::string state_url;
  std::string state_sync = "normal";
  int max_sessions = 64;
  long max_nodes = 5'000'000;
  long max_memory_mb = 0;
  int max_message_mb = 256;
  double idle_timeout = 3600;
  double stream_timeout = 3600;
  double keepalive_time = 60;
  double keepalive_timeout = 20;
  double shutdown_grace = 10;
  ralign::server::TlsFiles tls;
  std::string token_file;
  std::string health_listen;
  std::string metrics_listen;
};

// The default --state-dir: $RALIGN_STATE_DIR, else $XDG_STATE_HOME/ralign,
// else $HOME/.local/state/ralign (the container sets RALIGN_STATE_DIR to its
// volume); "" when none is set.
std::string default_state_dir() {
  if (const char* d = std::getenv("RALIGN_STATE_DIR")) return d;
  if (const char* x = std::getenv("XDG_STATE_HOME"); x && *x) return std::string(x) + "/ralign";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.local/state/ralign";
  return {};
}

std::chrono::seconds whole_seconds(double s) { return std::chrono::seconds(static_cast<long>(s)); }

// Keepalive: the server pings every connection that has been quiet for
// keepalive_time and closes it when a ping goes unanswered for
// keepalive_timeout, which cancels its calls, so a half-open Track stream
// ends and lets go of its session. Clients may ping every 10 s.
void set_keepalive(grpc::ServerBuilder& builder, const Config& c) {
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIME_MS, static_cast<int>(c.keepalive_time * 1000));
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_TIMEOUT_MS,
                             static_cast<int>(c.keepalive_timeout * 1000));
  builder.AddChannelArgument(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
  // Without this the server stops pinging a connection after two pings
  // with no data between them: exactly a stream waiting for its next frame.
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MAX_PINGS_WITHOUT_DATA, 0);
  builder.AddChannelArgument(GRPC_ARG_HTTP2_MIN_RECV_PING_INTERVAL_WITHOUT_DATA_MS, 10000);
}

// Backpressure: each stream reads ahead at most kStreamReadAhead bytes of
// frames (about 20 NACA0012 frames of 3 KiB; the handler reads the next one
// when its step is answered), the rest waits in the client under HTTP/2 flow
// control. gRPC's default grows every stream's window with its bandwidth
// estimate (BDP probing) to megabytes: 64 Track streams whose producer is
// faster than the server buffered 390 MB of frames in the server, and
// every stream ran past its deadline behind its backlog.
constexpr int kStreamReadAhead = 64 * 1024;

void set_flow_control(grpc::ServerBuilder& builder) {
  builder.AddChannelArgument(GRPC_ARG_HTTP2_BDP_PROBE, 0);
  builder.AddChannelArgument(GRPC_ARG_HTTP2_STREAM_LOOKAHEAD_BYTES, kStreamReadAhead);
}

// "host:port" with the port gRPC actually bound.
std::string bound_address(const std::string& listen, int port) {
  const auto colon = listen.rfind(':');
  const std::string host = colon == std::string::npos ? listen : listen.substr(0, colon);
  return host + ":" + std::to_string(port);
}

// This replica's name in the rows it holds: host and process, unique
// among replicas on one host.
std::string replica_name() {
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  return std::string(host) + "/" + std::to_string(getpid());
}

// --state-url's PostgreSQL database, else --state-dir's SQLite file, else none.
std::unique_ptr<ralign::server::StateStore> open_store(const Config& c) {
  using namespace ralign::server;
  if (!c.state_url.empty()) {
    return std::make_unique<PgStore>(c.state_url, replica_name(), c.state_sync == "full");
  }
  if (!c.state_dir.empty()) return std::make_unique<SessionDb>(c.state_dir, c.state_sync == "full");
  return nullptr;
}

int serve(const Config& config, const sigset_t& signals) {
  using namespace ralign::server;
  Limits limits;
  limits.max_sessions = config.max_sessions;
  limits.max_nodes = config.max_nodes;
  limits.max_memory_bytes = config.max_memory_mb << 20;
  limits.message_headroom_bytes = static_cast<long>(config.max_message_mb) << 20;
  limits.idle_timeout = whole_seconds(config.idle_timeout);
  limits.stream_timeout = whole_seconds(config.stream_timeout);
  Metrics metrics;
  std::unique_ptr<StateStore> opened = open_store(config);
  std::unique_ptr<StateStore> db;
  if (opened) db = std::make_unique<TimedStore>(*opened, metrics);
  SessionStore store(limits, db.get());
  if (db && db->shared()) {
    spdlog::info("state in {}, shared: sessions are loaded when called", db->where());
  } else if (db) {
    const auto t0 = std::chrono::steady_clock::now();
    const int restored = store.restore();
    metrics.restored(restored);
    spdlog::info("state in {}: {} sessions restored in {:.3f} s", db->where(), restored,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  } else {
    spdlog::warn("no --state-dir: sessions are lost when the server stops");
  }
  const auto credentials = server_credentials(config.tls);
  Authenticator auth = Authenticator::from_config(config.token_file, config.tls.enabled());
  const bool tokens = auth.tokens_on();
  const std::size_t token_count = auth.token_count();
  Service service(store, std::move(auth), &metrics);
  std::unique_ptr<MetricsHttp> metrics_http;
  if (!config.metrics_listen.empty()) {
    metrics_http = std::make_unique<MetricsHttp>(
        config.metrics_listen,
        [&] {
          Gauges g;
          g.sessions = static_cast<long>(store.size());
          g.memory_bytes =
              server_base_bytes() + limits.message_headroom_bytes + store.memory_in_use();
          g.memory_limit_bytes = limits.max_memory_bytes;
          g.serving = !service.draining();
          g.takeovers = store.takeovers();
          return metrics.render(g);
        },
        [&] { return !service.draining(); });
  }

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort(config.listen, credentials, &port);
  int health_port = 0;
  if (!config.health_listen.empty()) {
    builder.AddListeningPort(config.health_listen, grpc::InsecureServerCredentials(), &health_port);
  }
  builder.RegisterService(&service);
  set_keepalive(builder, config);
  set_flow_control(builder);
  const int max_bytes = config.max_message_mb * 1024 * 1024;
  builder.SetMaxReceiveMessageSize(max_bytes);
  builder.SetMaxSendMessageSize(max_bytes);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (!server || port == 0 || (!config.health_listen.empty() && health_port == 0)) {
    spdlog::error("cannot listen on {}{}", config.listen,
                  config.health_listen.empty() ? "" : " and " + config.health_listen);
    return 1;
  }
  const std::string address = bound_address(config.listen, port);
  // Before "listening on", which tests wait for.
  if (metrics_http) std::cout << "metrics on " << metrics_http->address() << std::endl;
  std::cout << "listening on " << address << std::endl;  // tests read this line
  if (health_port != 0) {
    std::cout << "health on " << bound_address(config.health_listen, health_port) << std::endl;
  }

  spdlog::info("{}{}; bearer tokens {}", config.tls.enabled() ? "TLS" : "plaintext",
               config.tls.client_ca.empty() ? "" : ", client certificates required",
               tokens ? "required (" + std::to_string(token_count) + " accepted)" : "off");
  if (tokens && !config.tls.enabled()) spdlog::warn("bearer tokens travel in plaintext: use TLS");
  spdlog::info(
      "listening on {} (max {} sessions, {} nodes, {} MB memory, {} MB messages, idle timeout {} "
      "s, stream timeout {} s, keepalive {} s / {} s)",
      address, config.max_sessions, config.max_nodes,
      config.max_memory_mb ? std::to_string(config.max_memory_mb) : "unlimited",
      config.max_message_mb, config.idle_timeout, config.stream_timeout, config.keepalive_time,
      config.keepalive_timeout);
  store.start_reaper();

  int signal = 0;
  sigwait(&signals, &signal);
  spdlog::info("{}: shutting down ({} sessions)", signal == SIGTERM ? "SIGTERM" : "SIGINT",
               store.size());
  server->GetHealthCheckService()->Shutdown();  // health answers NOT_SERVING from now on
  const auto grace = std::chrono::milliseconds(static_cast<long>(config.shutdown_grace * 1000));
  if (!service.drain(grace)) spdlog::warn("steps still running after the grace period");
  // Cancels what is left: streams waiting for their next frame.
  server->Shutdown(std::chrono::system_clock::now());
  server->Wait();
  store.stop_reaper();
  spdlog::info("stopped");
  return 0;
}

// One malloc arena for every thread. A session's steps run on whichever gRPC
// thread takes the call, and with glibc's default (8 arenas a core) every
// thread's arena keeps the peak of the steps it ran: the resident size grows
// to up to twice what one step needs (bench/session_memory.cpp), which no
// memory estimate can follow. The price is one lock for every thread's
// allocations: within noise for a loopback step (bench/README.md,
// ralign_bench_service); heavily concurrent small calls may feel it more.
void one_malloc_arena() {
#if defined(__GLIBC__)
  mallopt(M_ARENA_MAX, 1);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  ralign::keep_step_buffers_on_heap();  // steps on large meshes without a page fault a page
  one_malloc_arena();
  Config config;
  config.state_dir = default_state_dir();
  CLI::App app{"ralign-server: moving-mesh alignment (projecting/smoothing) over gRPC"};
  app.add_option("--listen", config.listen, "address to listen on; port 0 picks a free port")
      ->capture_default_str();
  app.add_option("--log-level", config.log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
  app.add_option("--state-dir", config.state_dir,
                 "directory of the session database, restored on start ('' = no persistence; "
                 "default $RALIGN_STATE_DIR, else $XDG_STATE_HOME/ralign or "
                 "~/.local/state/ralign)")
      ->capture_default_str();
  app.add_option("--state-url", config.state_url,
                 "postgresql://... : keep sessions in this PostgreSQL database, shared by every "
                 "replica (a replica serves the sessions it is called for and takes over those "
                 "another held); instead of --state-dir")
      ->envname("RALIGN_STATE_URL");
  app.add_option("--state-sync", config.state_sync,
                 "normal: a commit survives the process being killed (and, with --state-url, "
                 "PostgreSQL being restarted); full: also a power loss, or PostgreSQL's host "
                 "crashing (an fsync a commit)")
      ->check(CLI::IsMember({"normal", "full"}))
      ->capture_default_str();
  app.add_option("--max-sessions", config.max_sessions, "sessions held at once (0 = unlimited)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--max-nodes", config.max_nodes, "nodes of one mesh (0 = unlimited)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--max-memory-mb", config.max_memory_mb,
                 "memory of the server and its sessions (estimated from their meshes), in MiB; "
                 "a session that would pass it is refused (0 = unlimited)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--max-message-mb", config.max_message_mb,
                 "largest message received or sent, in MiB")
      ->check(CLI::Range(1, 2047))
      ->capture_default_str();
  app.add_option("--idle-timeout", config.idle_timeout,
                 "close sessions unused for this many seconds (0 = never)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--stream-timeout", config.stream_timeout,
                 "end a Track stream that sends no frame for this many seconds (0 = never)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--keepalive-time", config.keepalive_time,
                 "ping a connection quiet for this many seconds")
      ->check(CLI::Range(0.001, 86400.0))
      ->capture_default_str();
  app.add_option("--keepalive-timeout", config.keepalive_timeout,
                 "close a connection whose ping is not answered in this many seconds")
      ->check(CLI::Range(0.001, 86400.0))
      ->capture_default_str();
  app.add_option("--shutdown-grace", config.shutdown_grace,
                 "seconds calls in flight get to finish on SIGTERM/SIGINT")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--tls-cert", config.tls.cert, "PEM certificate chain: serve TLS")
      ->check(CLI::ExistingFile);
  app.add_option("--tls-key", config.tls.key, "PEM private key of --tls-cert")
      ->check(CLI::ExistingFile);
  app.add_option("--tls-client-ca", config.tls.client_ca,
                 "PEM CA bundle: require client certificates it signed")
      ->check(CLI::ExistingFile);
  app.add_option("--token-file", config.token_file,
                 "bearer tokens, one a line: require one on every call (default: $RALIGN_TOKEN)")
      ->check(CLI::ExistingFile);
  app.add_option("--health-listen", config.health_listen,
                 "extra plaintext address for health probes (with TLS: health checks only)");
  app.add_option("--metrics-listen", config.metrics_listen,
                 "address to serve Prometheus metrics on (GET /metrics) and an HTTP health "
                 "check (GET /healthz: 200 serving, 503 draining); port 0 picks one");
  CLI11_PARSE(app, argc, argv);

  // Block the signals in every thread (gRPC's included) before any starts;
  // serve() waits for them with sigwait.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  auto logger = spdlog::stderr_color_mt("ralign-server");
  logger->set_level(spdlog::level::from_str(config.log_level));
  spdlog::set_default_logger(logger);
  try {
    return serve(config, signals);
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return 1;
  }
}
