#include "ralign/client.hpp"

#include <grpc/grpc.h>
#include <grpcpp/grpcpp.h>

#include <algorithm>
#include <thread>
#include <utility>

#include "convert.hpp"
#include "credentials.hpp"
#include "grpc/health/v1/health.grpc.pb.h"
#include "ralign/io/mesh_io.hpp"
#include "ralign/v1/ralign.grpc.pb.h"

namespace ralign {

namespace {

using Clock = std::chrono::system_clock;

std::shared_ptr<grpc::Channel> make_channel(const std::string& server, int max_message_mb,
                                            const TlsOptions& tls) {
  grpc::ChannelArguments args;
  const int bytes = max_message_mb * 1024 * 1024;
  args.SetMaxReceiveMessageSize(bytes);
  args.SetMaxSendMessageSize(bytes);
  // A recreated channel must not reuse the old one's (broken) connection.
  args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
  return grpc::CreateCustomChannel(server, client::channel_credentials(tls), args);
}

[[noreturn]] void fail(const grpc::Status& s, const std::string& what) {
  throw ClientError(s.error_code(), what + ": " + s.error_message());
}

// The window state of ralign.proto: the committed mesh (start of the open
// window) and the pending (last aligned) iteration of the open window.
struct WindowState {
  std::optional<long> window;
  std::vector<double> committed;
  std::optional<std::vector<double>> pending;

  // A step for window w opens it when it is greater; the pending iteration
  // becomes the committed mesh. True when it did commit one.
  bool open(long w) {
    if (window && w <= *window) return false;
    window = w;
    if (!pending) return false;
    committed = std::move(*pending);
    pending.reset();
    return true;
  }
};

// base + the result's displacements (or its full positions when it has them).
std::vector<double> positions_of(const v1::StepResult& r, const std::vector<double>& base) {
  if (r.positions_size() == static_cast<int>(base.size())) return client::to_vector(r.positions());
  std::vector<double> p = base;
  for (int k = 0; k < r.moved_nodes_size(); ++k) {
    const std::size_t i = 3 * static_cast<std::size_t>(r.moved_nodes(k));
    if (i + 2 >= p.size()) continue;
    for (int c = 0; c < 3; ++c) p[i + c] += r.displacement(3 * k + c);
  }
  return p;
}

}  // namespace

ClientError::ClientError(int code_, const std::string& message)
    : std::runtime_error(message), code(code_) {}

bool ClientError::unreachable() const {
  return code == grpc::StatusCode::UNAVAILABLE || code == grpc::StatusCode::DEADLINE_EXCEEDED;
}

bool ClientError::bad_input() const {
  return code == grpc::StatusCode::INVALID_ARGUMENT || code == grpc::StatusCode::RESOURCE_EXHAUSTED;
}

Health check_health(const std::string& server, std::chrono::milliseconds deadline,
                    const std::string& service) {
  ClientOptions options;
  options.server = server;
  options.deadline = deadline;
  return check_health(options, service);
}

Health check_health(const ClientOptions& options, const std::string& service) {
  const std::string& server = options.server;
  auto stub = grpc::health::v1::Health::NewStub(make_channel(server, 4, options.tls));
  grpc::ClientContext ctx;
  ctx.set_deadline(Clock::now() + options.deadline);
  client::add_token(ctx, options.token);
  grpc::health::v1::HealthCheckRequest request;
  request.set_service(service);
  grpc::health::v1::HealthCheckResponse response;
  const grpc::Status s = stub->Check(&ctx, request, &response);
  if (s.error_code() == grpc::StatusCode::NOT_FOUND) return Health::Unknown;
  if (!s.ok()) fail(s, "health check of " + server);
  switch (response.status()) {
    case grpc::health::v1::HealthCheckResponse::SERVING:
      return Health::Serving;
    case grpc::health::v1::HealthCheckResponse::NOT_SERVING:
      return Health::NotServing;
    default:
      return Health::Unknown;
  }
}

struct Client::Impl {
  ClientOptions options;
  std::shared_ptr<grpc::Channel> channel;
  std::unique_ptr<v1::AlignmentService::Stub> stub;

  std::string session_id;
  std::vector<double> reference;
  std::vector<int> triangles;
  WindowState mine;    // what the solver has been told
  WindowState server;  // a mirror of the server's session
  // The curves of every committed window (its last aligned iteration), for replay.
  struct Committed {
    long window;
    std::vector<CurveSpec> curves;
  };
  std::vector<Committed> history;
  std::vector<CurveSpec> pending_curves;  // of mine.pending
  int reconnects = 0, replays = 0;

  explicit Impl(ClientOptions o) : options(std::move(o)) { connect(); }

  void connect() {
    channel = make_channel(options.server, options.max_message_mb, options.tls);
    stub = v1::AlignmentService::NewStub(channel);
  }

  // One RPC; after UNAVAILABLE a fresh channel and a retry. The deadline
  // bounds the whole call, retries included.
  template <class Rpc>
  grpc::Status call(Rpc&& rpc) {
    const auto give_up = Clock::now() + options.deadline;
    auto backoff = options.retry_backoff;
    for (int attempt = 0;; ++attempt) {
      grpc::ClientContext ctx;
      ctx.set_deadline(give_up);
      client::add_token(ctx, options.token);
      const grpc::Status s = rpc(ctx);
      if (s.error_code() != grpc::StatusCode::UNAVAILABLE || attempt >= options.retries ||
          Clock::now() + backoff >= give_up) {
        return s;
      }
      std::this_thread::sleep_for(backoff);
      backoff *= 2;
      connect();
      ++reconnects;
      channel->WaitForConnected(std::min(Clock::now() + options.connect_timeout, give_up));
    }
  }

  SessionInfo create_session() {
    v1::CreateSessionRequest request;
    request.mutable_mesh()->mutable_node_xyz()->Add(reference.begin(), reference.end());
    request.mutable_mesh()->mutable_triangles()->Add(triangles.begin(), triangles.end());
    client::to_proto(options.align, request.mutable_options());
    v1::CreateSessionResponse response;
    const grpc::Status s = call(
        [&](grpc::ClientContext& ctx) { return stub->CreateSession(&ctx, request, &response); });
    if (!s.ok()) fail(s, "CreateSession on " + options.server);
    session_id = response.session_id();
    server = WindowState{std::nullopt, reference, std::nullopt};
    const v1::MeshSummary& m = response.summary();
    SessionInfo info;
    info.id = session_id;
    info.nodes = m.nodes();
    info.triangles = m.triangles();
    info.inverted = m.inverted();
    info.flipped = m.flipped();
    info.min_quality = m.min_quality();
    info.mean_quality = m.mean_quality();
    info.warnings.assign(m.warnings().begin(), m.warnings().end());
    return info;
  }

  // Puts the server's mirror through a result the server solved.
  std::vector<double> apply(long window, const v1::StepResult& r) {
    server.open(window);
    std::vector<double> p = positions_of(r, server.committed);
    if (r.status() == v1::StepResult::ALIGNED) server.pending = p;
    return p;
  }

  // A new session brought to the state the lost one had: every committed
  // window again, then the open window's pending iteration.
  void recover() {
    create_session();
    const auto replay_step = [&](long window, const std::vector<CurveSpec>& curves) {
      v1::AlignRequest request;
      request.set_session_id(session_id);
      request.set_window(window);
      request.set_include_positions(true);
      client::to_proto(curves, request.mutable_curves());
      v1::StepResult result;
      const grpc::Status s =
          call([&](grpc::ClientContext& ctx) { return stub->Align(&ctx, request, &result); });
      if (!s.ok()) fail(s, "replaying window " + std::to_string(window));
      if (result.status() != v1::StepResult::ALIGNED) {
        throw ClientError(grpc::StatusCode::ABORTED, "replaying window " + std::to_string(window) +
                                                         " did not align: " + result.message());
      }
      apply(window, result);
    };
    for (const Committed& c : history) replay_step(c.window, c.curves);
    if (mine.pending) replay_step(*mine.window, pending_curves);
    ++replays;
  }

  // Align, recreating a lost session once.
  grpc::Status align(v1::AlignRequest& request, v1::StepResult* result) {
    for (int round = 0;; ++round) {
      request.set_session_id(session_id);
      const grpc::Status s =
          call([&](grpc::ClientContext& ctx) { return stub->Align(&ctx, request, result); });
      if (s.error_code() != grpc::StatusCode::NOT_FOUND || !options.replay || round > 0) return s;
      recover();
    }
  }

  void require_session() const {
    if (session_id.empty()) {
      throw ClientError(grpc::StatusCode::FAILED_PRECONDITION, "no session: call open() first");
    }
  }
};

Client::Client(ClientOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}

Client::~Client() {
  if (!impl_ || impl_->session_id.empty()) return;
  grpc::ClientContext ctx;  // best effort, no retry
  ctx.set_deadline(Clock::now() + std::chrono::seconds(2));
  client::add_token(ctx, impl_->options.token);
  v1::CloseSessionRequest request;
  request.set_session_id(impl_->session_id);
  v1::CloseSessionResponse response;
  impl_->stub->CloseSession(&ctx, request, &response);
}

Client::Client(Client&&) noexcept = default;
Client& Client::operator=(Client&&) noexcept = default;

SessionInfo Client::open(std::vector<double> xyz, std::vector<int> triangles) {
  if (!impl_->session_id.empty()) close();
  impl_->reference = std::move(xyz);
  impl_->triangles = std::move(triangles);
  impl_->mine = WindowState{std::nullopt, impl_->reference, std::nullopt};
  impl_->history.clear();
  return impl_->create_session();
}

SessionInfo Client::open(const Mesh& mesh) {
  std::vector<double> xyz;
  xyz.reserve(3 * mesh.nodes.size());
  for (const Vec3& p : mesh.nodes) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  std::vector<int> tris;
  tris.reserve(3 * mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) tris.insert(tris.end(), t.begin(), t.end());
  return open(std::move(xyz), std::move(tris));
}

SessionInfo Client::open_file(const std::string& path) {
  io::ReadResult read = io::read_mesh(path);
  SessionInfo info = open(read.mesh);
  info.flipped += read.flipped;
  info.warnings.insert(info.warnings.begin(), read.warnings.begin(), read.warnings.end());
  return info;
}

Step Client::advance(const std::vector<CurveSpec>& curves) {
  return advance(curves, impl_->mine.window ? *impl_->mine.window + 1 : 0, 0);
}

Step Client::advance(const std::vector<CurveSpec>& curves, long window, int iteration) {
  Impl& m = *impl_;
  m.require_session();
  v1::AlignRequest request;
  request.set_window(window);
  request.set_iteration(iteration);
  client::to_proto(curves, request.mutable_curves());
  v1::StepResult result;
  const grpc::Status s = m.align(request, &result);

  Step step;
  step.window = window;
  step.iteration = iteration;
  if (s.error_code() == grpc::StatusCode::INVALID_ARGUMENT) {  // refused; nothing changed
    step.status = AlignStatus::Rejected;
    step.message = s.error_message();
    step.report.message = step.message;
    step.positions = m.mine.committed;
    step.displacement.assign(step.positions.size(), 0.0);
    return step;
  }
  if (!s.ok()) fail(s, "Align window " + std::to_string(window));

  std::vector<double> positions = m.apply(window, result);
  const std::optional<long> closed = m.mine.window;
  if (m.mine.open(window)) m.history.push_back({*closed, std::move(m.pending_curves)});
  if (result.status() == v1::StepResult::ALIGNED) {
    m.mine.pending = positions;
    m.pending_curves = curves;
  }
  step.status = client::to_status(result.status());
  step.message = result.message();
  step.report = client::to_report(result.report(), result.status(), result.message());
  step.positions = std::move(positions);
  step.displacement.resize(step.positions.size());
  for (std::size_t k = 0; k < step.positions.size(); ++k) {
    step.displacement[k] = step.positions[k] - m.mine.committed[k];
  }
  for (std::size_t i = 0; 3 * i + 2 < step.displacement.size(); ++i) {
    const double* d = &step.displacement[3 * i];
    if (d[0] != 0 || d[1] != 0 || d[2] != 0) step.moved.push_back(static_cast<int>(i));
  }
  return step;
}

SessionMesh Client::current_mesh() {
  Impl& m = *impl_;
  m.require_session();
  v1::GetMeshRequest request;
  v1::GetMeshResponse response;
  grpc::Status s;
  for (int round = 0;; ++round) {
    request.set_session_id(m.session_id);
    s = m.call([&](grpc::ClientContext& ctx) { return m.stub->GetMesh(&ctx, request, &response); });
    if (s.error_code() != grpc::StatusCode::NOT_FOUND || !m.options.replay || round > 0) break;
    m.recover();
  }
  if (!s.ok()) fail(s, "GetMesh");
  SessionMesh mesh;
  mesh.current = client::to_vector(response.current_xyz());
  mesh.committed = client::to_vector(response.committed_xyz());
  mesh.reference = client::to_vector(response.reference_xyz());
  mesh.triangles = client::to_vector(response.triangles());
  if (response.has_window()) mesh.window = response.window();
  mesh.has_pending = response.has_pending();
  return mesh;
}

void Client::reset() {
  Impl& m = *impl_;
  m.require_session();
  v1::ResetSessionRequest request;
  request.set_session_id(m.session_id);
  v1::ResetSessionResponse response;
  const grpc::Status s = m.call(
      [&](grpc::ClientContext& ctx) { return m.stub->ResetSession(&ctx, request, &response); });
  // A session the server lost is as good as reset: a new one starts there.
  if (s.error_code() == grpc::StatusCode::NOT_FOUND && m.options.replay) {
    m.create_session();
  } else if (!s.ok()) {
    fail(s, "ResetSession");
  }
  m.mine = WindowState{std::nullopt, m.reference, std::nullopt};
  m.server = m.mine;
  m.history.clear();
  m.pending_curves.clear();
}

void Client::close() {
  Impl& m = *impl_;
  if (m.session_id.empty()) return;
  v1::CloseSessionRequest request;
  request.set_session_id(m.session_id);
  v1::CloseSessionResponse response;
  const grpc::Status s = m.call(
      [&](grpc::ClientContext& ctx) { return m.stub->CloseSession(&ctx, request, &response); });
  m.session_id.clear();
  if (!s.ok() && s.error_code() != grpc::StatusCode::NOT_FOUND) fail(s, "CloseSession");
}

const std::string& Client::session_id() const { return impl_->session_id; }
const std::vector<double>& Client::base() const { return impl_->mine.committed; }
const std::vector<double>& Client::reference() const { return impl_->reference; }
const std::vector<int>& Client::triangles() const { return impl_->triangles; }
std::optional<long> Client::window() const { return impl_->mine.window; }
void Client::set_deadline(std::chrono::milliseconds deadline) {
  impl_->options.deadline = deadline;
}
int Client::reconnects() const { return impl_->reconnects; }
int Client::replays() const { return impl_->replays; }

}  // namespace ralign
