// ralign-server: serves ralign.v1.AlignmentService, the standard health
// service and server reflection.
//
//   ralign-server --listen 127.0.0.1:0   # prints "listening on 127.0.0.1:PORT"
//
// SIGTERM or SIGINT shuts it down gracefully: it refuses new steps, lets the
// steps in flight finish and send their results (waiting up to
// --shutdown-grace seconds, then cancelling the calls, though a solve already
// running still completes), ends the streams and exits 0.
//
// Security (security.hpp): --tls-cert/--tls-key serve TLS, --tls-client-ca
// requires client certificates signed by that CA; --token-file (or
// $RALIGN_TOKEN) requires "authorization: Bearer <token>" on every
// AlignmentService call; --health-listen adds a plaintext port for probes,
// on which TLS servers answer health checks only.
#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <iostream>
#include <memory>
#include <string>

#include "ralign/allocator.hpp"
#include "security.hpp"
#include "service.hpp"
#include "session_store.hpp"

namespace {

struct Config {
  std::string listen = "127.0.0.1:50051";
  std::string log_level = "info";
  int max_sessions = 64;
  long max_nodes = 5'000'000;
  int max_message_mb = 256;
  double idle_timeout = 3600;
  double shutdown_grace = 10;
  ralign::server::TlsFiles tls;
  std::string token_file;
  std::string health_listen;
};

// "host:port" with the port gRPC actually bound.
std::string bound_address(const std::string& listen, int port) {
  const auto colon = listen.rfind(':');
  const std::string host = colon == std::string::npos ? listen : listen.substr(0, colon);
  return host + ":" + std::to_string(port);
}

int serve(const Config& config, const sigset_t& signals) {
  using namespace ralign::server;
  Limits limits;
  limits.max_sessions = config.max_sessions;
  limits.max_nodes = config.max_nodes;
  limits.idle_timeout = std::chrono::seconds(static_cast<long>(config.idle_timeout));
  SessionStore store(limits);
  const auto credentials = server_credentials(config.tls);
  Authenticator auth = Authenticator::from_config(config.token_file, config.tls.enabled());
  const bool tokens = auth.tokens_on();
  const std::size_t token_count = auth.token_count();
  Service service(store, std::move(auth));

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
  std::cout << "listening on " << address << std::endl;  // tests read this line
  if (health_port != 0) {
    std::cout << "health on " << bound_address(config.health_listen, health_port) << std::endl;
  }
  spdlog::info("{}{}; bearer tokens {}", config.tls.enabled() ? "TLS" : "plaintext",
               config.tls.client_ca.empty() ? "" : ", client certificates required",
               tokens ? "required (" + std::to_string(token_count) + " accepted)" : "off");
  if (tokens && !config.tls.enabled()) spdlog::warn("bearer tokens travel in plaintext: use TLS");
  spdlog::info("listening on {} (max {} sessions, {} nodes, {} MB messages, idle timeout {} s)",
               address, config.max_sessions, config.max_nodes, config.max_message_mb,
               config.idle_timeout);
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

}  // namespace

int main(int argc, char** argv) {
  ralign::keep_step_buffers_on_heap();  // steps on large meshes without a page fault a page
  Config config;
  CLI::App app{"ralign-server: moving-mesh alignment (projecting/smoothing) over gRPC"};
  app.add_option("--listen", config.listen, "address to listen on; port 0 picks a free port")
      ->capture_default_str();
  app.add_option("--log-level", config.log_level, "trace, debug, info, warn, error or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
      ->capture_default_str();
  app.add_option("--max-sessions", config.max_sessions, "sessions held at once (0 = unlimited)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--max-nodes", config.max_nodes, "nodes of one mesh (0 = unlimited)")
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
