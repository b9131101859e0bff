// The --metrics-listen endpoint: a small HTTP/1.1 server (civetweb) beside
// the gRPC one. GET /metrics: Metrics::render() (Prometheus text format
// 0.0.4); GET /healthz: 200 "serving" while the server serves, 503
// "draining" once it shuts down, for proxies whose health checks speak
// HTTP/1.1 rather than gRPC (docker/haproxy.cfg).
#pragma once

#include <functional>
#include <string>

struct mg_context;
struct mg_connection;

namespace ralign::server {

class MetricsHttp {
 public:
  // `body` renders /metrics; `serving` answers /healthz. Listens on
  // `address` (host:port, port 0 picks one); throws std::runtime_error when
  // it cannot.
  MetricsHttp(const std::string& address, std::function<std::string()> body,
              std::function<bool()> serving);
  ~MetricsHttp();
  MetricsHttp(const MetricsHttp&) = delete;
  MetricsHttp& operator=(const MetricsHttp&) = delete;
  // host:port as bound.
  const std::string& address() const { return address_; }

 private:
  static int handle(::mg_connection* c, void* self);
  std::function<std::string()> body_;
  std::function<bool()> serving_;
  mg_context* ctx_ = nullptr;
  std::string address_;
};

}  // namespace ralign::server
