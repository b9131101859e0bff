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

// Numbers a CreateSessionStream message carries: 1 MiB.
constexpr std::size_t kPartBytes = 1 << 20;

std::shared_ptr<grpc::Channel> make_channel(const std::string& server, int max_message_mb,
                                            const TlsOptions& tls,
                                            std::chrono::milliseconds keepalive = {}) {
  grpc::ChannelArguments args;
  const int bytes = max_message_mb * 1024 * 1024;
  args.SetMaxReceiveMessageSize(bytes);
  args.SetMaxSendMessageSize(bytes);
  // A recreated channel must not reuse the old one's (broken) connection.
  args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);
  if (keepalive.count() > 0) {
    args.SetInt(GRPC_ARG_KEEPALIVE_TIME_MS, static_cast<int>(keepalive.count()));
    args.SetInt(GRPC_ARG_KEEPALIVE_TIMEOUT_MS, 10000);
    args.SetInt(GRPC_ARG_KEEPALIVE_PERMIT_WITHOUT_CALLS, 1);
    args.SetInt(GRPC_ARG_HTTP2_MAX_PINGS_WITHOUT_DATA, 0);
  }
  return grpc::CreateCustomChannel(server, client::channel_credentials(tls), args);
}

// The call may not have reached a server, and a retry may reach one:
// UNAVAILABLE, or the stream cut off under it, which a proxy between the
// client and a replica that went away reports as CANCELLED (this client
// never cancels a call: it has deadlines), UNKNOWN "Stream removed" or
// INTERNAL "RST_STREAM" rather than UNAVAILABLE.
bool cut_off_status(const grpc::Status& s) {
  const auto code = s.error_code();
  if (code == grpc::StatusCode::UNAVAILABLE || code == grpc::StatusCode::CANCELLED) return true;
  const std::string& m = s.error_message();
  return (code == grpc::StatusCode::UNKNOWN || code == grpc::StatusCode::INTERNAL) &&
         (m.find("Stream removed") != std::string::npos ||
          m.find("RST_STREAM") != std::string::npos ||
          m.find("Socket closed") != std::string::npos);
}

[[noreturn]] void fail(const grpc::Status& s, const std::string& what) {
  throw ClientError(s.error_code(), what + ": " + s.error_message());
}

// The window state of ralign.proto as the solver has been told it: the
// committed mesh (start of the open window) and the pending (last aligned)
// iteration of the open window.
struct WindowState {
  std::optional<long> window;
  std::vector<double> committed;
  std::optional<std::vector<double>> pending;

  // A step for window w opens it when it is greater; the pending iteration
  // becomes the committed mesh.
  void open(long w) {
    if (window && w <= *window) return;
    window = w;
    if (pending) committed = std::move(*pending);
    pending.reset();
  }
};

// The server's session as far as the client knows it: the window state
// and its commit number.
struct ServerState : WindowState {
  long commit = 0;
  // The request that made `pending`, to send again if the server loses it.
  std::optional<v1::AlignRequest> pending_request;

  // The commit number a step for window w starts from.
  long base_for(long w) const { return commit + ((!window || w > *window) && pending ? 1 : 0); }
};

// The result's positions: its full positions when it has them, else the
// base with the moved nodes' positions (exact), or base + displacement.
std::vector<double> positions_of(const v1::StepResult& r, const std::vector<double>& base) {
  if (r.positions_size() == static_cast<int>(base.size())) return client::to_vector(r.positions());
  std::vector<double> p = base;
  const bool exact = r.moved_positions_size() == 3 * r.moved_nodes_size();
  for (int k = 0; k < r.moved_nodes_size(); ++k) {
    const std::size_t i = 3 * static_cast<std::size_t>(r.moved_nodes(k));
    if (i + 2 >= p.size()) continue;
    for (int c = 0; c < 3; ++c) {
      p[i + c] = exact ? r.moved_positions(3 * k + c) : p[i + c] + r.displacement(3 * k + c);
    }
  }
  return p;
}

SessionMesh to_session_mesh(const v1::GetMeshResponse& r) {
  SessionMesh mesh;
  mesh.current = client::to_vector(r.current_xyz());
  mesh.committed = client::to_vector(r.committed_xyz());
  mesh.reference = client::to_vector(r.reference_xyz());
  mesh.triangles = client::to_vector(r.triangles());
  if (r.has_window()) mesh.window = r.window();
  mesh.has_pending = r.has_pending();
  mesh.window_closed = r.window_closed();
  mesh.committed_window = r.committed_window();
  mesh.commit = r.commit();
  return mesh;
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
  std::string creating;  // the id of the session CreateSession is opening
  bool cut_off = false;  // the last call() had an attempt end UNAVAILABLE
  std::vector<double> reference;
  std::vector<int> triangles;
  WindowState mine;    // what the solver has been told
  ServerState server;  // a mirror of the server's session
  int reconnects = 0, resends = 0, recreations = 0, recovered = 0;

  explicit Impl(ClientOptions o) : options(std::move(o)) { connect(); }

  void connect() {
    channel =
        make_channel(options.server, options.max_message_mb, options.tls, options.keepalive_time);
    stub = v1::AlignmentService::NewStub(channel);
  }

  // One RPC; after UNAVAILABLE (or a stream cut off) a fresh channel and a retry. The deadline
  // bounds the whole call, retries included.
  template <class Rpc>
  grpc::Status call(Rpc&& rpc) {
    const auto give_up = Clock::now() + options.deadline;
    auto backoff = options.retry_backoff;
    cut_off = false;
    for (int attempt = 0;; ++attempt) {
      grpc::ClientContext ctx;
      ctx.set_deadline(give_up);
      client::add_token(ctx, options.token);
      client::add_session(ctx, creating.empty() ? session_id : creating);
      const grpc::Status s = rpc(ctx);
      const bool retry = cut_off_status(s);
      cut_off = cut_off || retry;
      if (!retry || attempt >= options.retries || Clock::now() + backoff >= give_up) {
        return s;
      }
      std::this_thread::sleep_for(backoff);
      backoff *= 2;
      connect();
      ++reconnects;
      channel->WaitForConnected(std::min(Clock::now() + options.connect_timeout, give_up));
    }
  }

  // CreateSessionStream: the options and the mesh in parts of 1 MiB.
  // The id is the client's (CreateSessionRequest.session_id), so that a
  // proxy routing by the session header creates the session on the replica
  // that will serve it; a server that picks its own is followed.
  SessionInfo create_session() {
    v1::CreateSessionResponse response;
    creating = client::new_session_id();
    const grpc::Status s = call([&](grpc::ClientContext& ctx) {
      auto writer = stub->CreateSessionStream(&ctx, &response);
      v1::CreateSessionRequest part;
      part.set_session_id(creating);
      client::to_proto(options.align, part.mutable_options());
      const std::size_t doubles = kPartBytes / sizeof(double), ints = kPartBytes / sizeof(int);
      std::size_t x = 0, t = 0;
      do {
        v1::Mesh* m = part.mutable_mesh();  // the first part may be empty of numbers
        const std::size_t nx = std::min(doubles, reference.size() - x);
        m->mutable_node_xyz()->Add(reference.begin() + x, reference.begin() + x + nx);
        x += nx;
        const std::size_t nt = nx == 0 ? std::min(ints, triangles.size() - t) : 0;
        m->mutable_triangles()->Add(triangles.begin() + t, triangles.begin() + t + nt);
        t += nt;
        if (!writer->Write(part)) break;  // the server stopped reading: Finish says why
        part.Clear();
      } while (x < reference.size() || t < triangles.size());
      writer->WritesDone();
      return writer->Finish();
    });
    // A creation whose answer was cut off may have been made: the id is ours.
    if (cut_off && s.error_code() == grpc::StatusCode::ALREADY_EXISTS) {
      response.set_session_id(creating);
      response.mutable_summary()->set_nodes(static_cast<int>(reference.size() / 3));
      response.mutable_summary()->set_triangles(static_cast<int>(triangles.size() / 3));
    } else if (!s.ok()) {
      creating.clear();
      fail(s, "CreateSession on " + options.server);
    }
    creating.clear();
    session_id = response.session_id();
    server = ServerState{};
    server.committed = reference;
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

  // GetMeshStream, put together. An empty `arrays` with select: the
  // window state alone.
  grpc::Status fetch_mesh(v1::GetMeshResponse* out, bool select = false,
                          std::initializer_list<v1::MeshArray> arrays = {}) {
    v1::GetMeshRequest request;
    request.set_session_id(session_id);
    request.set_select_arrays(select);
    for (v1::MeshArray a : arrays) request.add_arrays(a);
    return call([&](grpc::ClientContext& ctx) {
      out->Clear();
      auto reader = stub->GetMeshStream(&ctx, request);
      v1::GetMeshResponse part;
      while (reader->Read(&part)) out->MergeFrom(part);
      return reader->Finish();
    });
  }

  // The mirror takes the server's word (after a resync or an attach).
  void adopt(const v1::GetMeshResponse& m) {
    server.window.reset();
    if (m.has_window()) server.window = m.window();
    server.committed = client::to_vector(m.committed_xyz());
    server.pending.reset();
    if (m.has_pending()) server.pending = client::to_vector(m.current_xyz());
    server.pending_request.reset();
    server.commit = m.commit();
  }

  // The server's session is not at the base the client expected (ABORTED):
  // either it lost the pending iteration in a restart, which is sent again,
  // or its state moved on, which the mirror takes.
  void resync() {
    v1::GetMeshResponse m;
    const grpc::Status s = fetch_mesh(&m, true, {v1::COMMITTED, v1::CURRENT});
    if (!s.ok()) fail(s, "GetMesh of session " + session_id);
    const bool lost_pending = server.pending && server.pending_request && !m.has_pending() &&
                              m.commit() == server.commit && m.has_window() &&
                              server.window == m.window();
    if (!lost_pending) {
      adopt(m);
      return;
    }
    v1::AlignRequest again = *server.pending_request;
    again.set_session_id(session_id);
    again.set_expect_base_commit(server.commit);
    v1::StepResult r;
    const grpc::Status sent =
        call([&](grpc::ClientContext& ctx) { return stub->Align(&ctx, again, &r); });
    if (!sent.ok() || r.status() != v1::StepResult::ALIGNED) {
      adopt(m);  // the state as the server has it; the step goes on from there
      return;
    }
    server.pending = positions_of(r, server.committed);
    ++resends;
  }

  // A lost session opened anew: the server's base is the reference mesh.
  void recreate() {
    create_session();
    ++recreations;
  }

  // A converged step whose attempt was cut off (a replica killed, a
  // connection lost) may have been committed before its answer was lost;
  // its retry, the client's or a proxy's, is then refused, the window being
  // closed. When the server's committed state is this step's commit (its
  // window, closed, one commit past the base the step expected: this
  // client is the session's only writer), it is the step's result bit for
  // bit, and the answer is made from it (the report is lost).
  bool recover_commit(const v1::AlignRequest& request, v1::StepResult* result) {
    if (!request.converged()) return false;  // not committed: a retry solves it again
    const long expected = request.expect_base_commit();
    v1::GetMeshResponse m;
    if (!fetch_mesh(&m, true, {v1::COMMITTED}).ok()) return false;
    if (!m.has_window() || m.window() != request.window() || !m.window_closed() ||
        m.committed_window() != request.window() || m.commit() != expected + 1) {
      return false;
    }
    const bool opens = !server.window || request.window() > *server.window;
    const std::vector<double>& base = opens && server.pending ? *server.pending : server.committed;
    if (m.committed_xyz_size() != static_cast<int>(base.size())) return false;
    result->Clear();
    result->set_window(request.window());
    result->set_iteration(request.iteration());
    result->set_time(request.time());
    result->set_status(v1::StepResult::ALIGNED);
    result->set_message(
        "the answer was lost with its connection; the step had been committed, "
        "and this is the committed state");
    result->set_base(v1::StepResult::COMMITTED);
    result->set_session_window(m.window());
    result->set_base_commit(expected);
    result->set_committed(true);
    result->set_commit(m.commit());
    for (std::size_t i = 0; 3 * i + 2 < base.size(); ++i) {
      const double* b = &base[3 * i];
      const double* c = &m.committed_xyz()[static_cast<int>(3 * i)];
      if (b[0] == c[0] && b[1] == c[1] && b[2] == c[2]) continue;
      result->add_moved_nodes(static_cast<int>(i));
      for (int k = 0; k < 3; ++k) {
        result->add_displacement(c[k] - b[k]);
        result->add_moved_positions(c[k]);
      }
    }
    ++recovered;
    return true;
  }

  // Align against the base the mirror expects: resyncs once on ABORTED,
  // recreates a lost session once.
  grpc::Status align(v1::AlignRequest& request, v1::StepResult* result) {
    bool resynced = false, recreated = false;
    for (;;) {
      request.set_session_id(session_id);
      request.set_expect_base_commit(server.base_for(request.window()));
      const grpc::Status s =
          call([&](grpc::ClientContext& ctx) { return stub->Align(&ctx, request, result); });
      // Not only after a retry of its own: a proxy may have retried the call.
      if (s.error_code() == grpc::StatusCode::INVALID_ARGUMENT && recover_commit(request, result)) {
        return grpc::Status::OK;
      }
      if (s.error_code() == grpc::StatusCode::ABORTED && !resynced) {
        resynced = true;
        resync();
      } else if (s.error_code() == grpc::StatusCode::NOT_FOUND && options.recreate_lost &&
                 !recreated) {
        recreated = true;
        recreate();
      } else {
        return s;
      }
    }
  }

  // Puts the server's mirror through a result the server solved.
  std::vector<double> apply(const v1::AlignRequest& request, const v1::StepResult& r) {
    const long w = request.window();
    if (!server.window || w > *server.window) server.pending_request.reset();
    server.open(w);
    server.commit = r.commit();
    std::vector<double> p = positions_of(r, server.committed);
    if (r.committed()) {
      server.committed = p;
      server.pending.reset();
      server.pending_request.reset();
    } else if (r.status() == v1::StepResult::ALIGNED) {
      server.pending = p;
      server.pending_request = request;
    }
    return p;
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
  client::add_session(ctx, impl_->session_id);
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

void Client::attach(const std::string& session_id) {
  Impl& m = *impl_;
  if (!m.session_id.empty() && m.session_id != session_id) close();
  m.session_id = session_id;
  v1::GetMeshResponse mesh;
  const grpc::Status s = m.fetch_mesh(&mesh);
  if (!s.ok()) {
    m.session_id.clear();
    fail(s, "attaching to session " + session_id);
  }
  m.reference = client::to_vector(mesh.reference_xyz());
  m.triangles = client::to_vector(mesh.triangles());
  m.adopt(mesh);
  m.mine = m.server;
}

Step Client::advance(const std::vector<CurveSpec>& curves) {
  return advance(curves, impl_->mine.window ? *impl_->mine.window + 1 : 0, 0);
}

Step Client::advance(const std::vector<CurveSpec>& curves, long window, int iteration,
                     bool converged) {
  Impl& m = *impl_;
  m.require_session();
  v1::AlignRequest request;
  request.set_window(window);
  request.set_iteration(iteration);
  request.set_converged(converged);
  request.set_include_moved_positions(true);  // the mirror holds the server's states to the bit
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
    step.base_window = -1;
    step.base_commit = step.commit = m.server.commit;
    return step;
  }
  if (!s.ok()) fail(s, "Align window " + std::to_string(window));

  std::vector<double> positions = m.apply(request, result);
  m.mine.open(window);
  step.displacement.resize(positions.size());
  for (std::size_t k = 0; k < positions.size(); ++k) {
    step.displacement[k] = positions[k] - m.mine.committed[k];
  }
  if (result.committed()) {
    m.mine.committed = positions;
    m.mine.pending.reset();
  } else if (result.status() == v1::StepResult::ALIGNED) {
    m.mine.pending = positions;
  }
  step.status = client::to_status(result.status());
  step.message = result.message();
  step.report = client::to_report(result.report(), result.status(), result.message());
  step.positions = std::move(positions);
  for (std::size_t i = 0; 3 * i + 2 < step.displacement.size(); ++i) {
    const double* d = &step.displacement[3 * i];
    if (d[0] != 0 || d[1] != 0 || d[2] != 0) step.moved.push_back(static_cast<int>(i));
  }
  step.base_window = result.base_window();
  step.base_commit = result.base_commit();
  step.committed = result.committed();
  step.commit = result.commit();
  return step;
}

SessionMesh Client::current_mesh() {
  Impl& m = *impl_;
  m.require_session();
  v1::GetMeshResponse response;
  grpc::Status s = m.fetch_mesh(&response);
  if (s.error_code() == grpc::StatusCode::NOT_FOUND && m.options.recreate_lost) {
    m.recreate();
    s = m.fetch_mesh(&response);
  }
  if (!s.ok()) fail(s, "GetMesh");
  return to_session_mesh(response);
}

void Client::reset() {
  Impl& m = *impl_;
  m.require_session();
  v1::ResetSessionRequest request;
  request.set_session_id(m.session_id);
  v1::ResetSessionResponse response;
  const grpc::Status s = m.call(
      [&](grpc::ClientContext& ctx) { return m.stub->ResetSession(&ctx, request, &response); });
  const long commit = m.server.commit + 1;
  // A session the server lost is as good as reset: a new one starts there.
  if (s.error_code() == grpc::StatusCode::NOT_FOUND && m.options.recreate_lost) {
    m.recreate();
  } else if (!s.ok()) {
    fail(s, "ResetSession");
  } else {
    m.server = ServerState{};
    m.server.committed = m.reference;
    m.server.commit = commit;
  }
  m.mine = WindowState{std::nullopt, m.reference, std::nullopt};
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

void Client::detach() { impl_->session_id.clear(); }

const std::string& Client::session_id() const { return impl_->session_id; }
const std::vector<double>& Client::base() const { return impl_->mine.committed; }
const std::vector<double>& Client::reference() const { return impl_->reference; }
const std::vector<int>& Client::triangles() const { return impl_->triangles; }
std::optional<long> Client::window() const { return impl_->mine.window; }
void Client::set_deadline(std::chrono::milliseconds deadline) {
  impl_->options.deadline = deadline;
}
int Client::reconnects() const { return impl_->reconnects; }
int Client::resends() const { return impl_->resends; }
int Client::recreations() const { return impl_->recreations; }
int Client::recovered() const { return impl_->recovered; }

}  // namespace ralign
