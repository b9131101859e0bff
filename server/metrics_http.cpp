#include "metrics_http.hpp"

#include <civetweb.h>

#include <cstring>
#include <stdexcept>

namespace ralign::server {

namespace {

void reply(::mg_connection* c, int code, const char* type, const std::string& body) {
  mg_printf(c,
            "HTTP/1.1 %d %s\r\nContent-Type: %s\r\nContent-Length: %zu\r\n"
            "Cache-Control: no-store\r\nConnection: close\r\n\r\n",
            code,
            code == 200   ? "OK"
            : code == 404 ? "Not Found"
                          : "Service Unavailable",
            type, body.size());
  mg_write(c, body.data(), body.size());
}

}  // namespace

MetricsHttp::MetricsHttp(const std::string& address, std::function<std::string()> body,
                         std::function<bool()> serving)
    : body_(std::move(body)), serving_(std::move(serving)) {
  // civetweb takes "host:port"; two threads answer a scrape and a probe at once.
  const char* options[] = {"listening_ports",    address.c_str(), "num_threads", "2",
                           "request_timeout_ms", "5000",          nullptr};
  mg_callbacks callbacks{};
  ctx_ = mg_start(&callbacks, nullptr, options);
  if (!ctx_) throw std::runtime_error("cannot serve metrics on " + address);
  mg_set_request_handler(ctx_, "/", &MetricsHttp::handle, this);
  mg_server_port port{};
  if (mg_get_server_ports(ctx_, 1, &port) < 1) {
    mg_stop(ctx_);
    throw std::runtime_error("metrics on " + address + ": no port bound");
  }
  const auto colon = address.rfind(':');
  address_ = (colon == std::string::npos ? std::string("0.0.0.0") : address.substr(0, colon)) +
             ":" + std::to_string(port.port);
}

MetricsHttp::~MetricsHttp() {
  if (ctx_) mg_stop(ctx_);
}

int MetricsHttp::handle(::mg_connection* c, void* self_) {
  auto* self = static_cast<MetricsHttp*>(self_);
  const mg_request_info* r = mg_get_request_info(c);
  const std::string uri = r->local_uri ? r->local_uri : "";
  if (uri == "/metrics") {
    reply(c, 200, "text/plain; version=0.0.4; charset=utf-8", self->body_());
  } else if (uri == "/healthz") {
    const bool up = self->serving_();
    reply(c, up ? 200 : 503, "text/plain", up ? "serving\n" : "draining\n");
  } else {
    reply(c, 404, "text/plain", "ralign-server: /metrics or /healthz\n");
  }
  return 1;  // answered
}

}  // namespace ralign::server
