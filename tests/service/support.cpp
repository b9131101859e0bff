#include "support.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <thread>

#include "convert.hpp"

namespace ralign::test {

namespace {

using namespace std::chrono_literals;

// fork + exec with stdout on a pipe; returns the child's pid and the read end.
pid_t spawn(const std::vector<std::string>& argv, int* stdout_fd) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  close(fds[1]);
  *stdout_fd = fds[0];
  return pid;
}

int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "ralign-test-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

ServerProcess::ServerProcess(std::vector<std::string> args, const std::string& listen) {
  std::vector<std::string> argv = {RALIGN_SERVER_BINARY, "--listen", listen, "--log-level", "warn"};
  if (std::find(args.begin(), args.end(), "--state-dir") == args.end()) {
    own_state_ = std::make_unique<TempDir>();
    argv.insert(argv.end(), {"--state-dir", own_state_->path()});
  }
  argv.insert(argv.end(), args.begin(), args.end());
  pid_ = spawn(argv, &stdout_fd_);

  // Read stdout until "listening on HOST:PORT".
  const std::string marker = "listening on ";
  std::string out;
  const auto complete = [&] {
    const auto at = out.find(marker);
    return at != std::string::npos && out.find('\n', at) != std::string::npos;
  };
  const auto until = std::chrono::steady_clock::now() + 30s;
  while (!complete()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        until - std::chrono::steady_clock::now());
    pollfd p{stdout_fd_, POLLIN, 0};
    if (left.count() <= 0 || poll(&p, 1, static_cast<int>(left.count())) <= 0) break;
    char buf[256];
    const ssize_t n = read(stdout_fd_, buf, sizeof buf);
    if (n <= 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  const auto at = out.find(marker);
  const auto eol = at == std::string::npos ? std::string::npos : out.find('\n', at);
  if (eol == std::string::npos) {
    kill_hard();
    throw std::runtime_error("ralign-server did not print its address; stdout: " + out);
  }
  address_ = out.substr(at + marker.size(), eol - at - marker.size());
  port_ = std::stoi(address_.substr(address_.rfind(':') + 1));
  // "metrics on HOST:PORT" comes before "listening on".
  const auto metrics = out.find("metrics on ");
  if (metrics != std::string::npos && metrics < at) {
    const std::string m = out.substr(metrics, out.find('\n', metrics) - metrics);
    metrics_port_ = std::stoi(m.substr(m.rfind(':') + 1));
  }
}

ServerProcess::~ServerProcess() {
  if (running()) terminate();
  if (stdout_fd_ >= 0) close(stdout_fd_);
}

int ServerProcess::wait_for_exit(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (true) {
    int status = 0;
    const pid_t r = waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      pid_ = -1;
      return exit_code_of(status);
    }
    if (r < 0 || std::chrono::steady_clock::now() > until) return -2;
    std::this_thread::sleep_for(10ms);
  }
}

int ServerProcess::terminate(std::chrono::seconds timeout) {
  if (!running()) return -1;
  ::kill(pid_, SIGTERM);
  const int code = wait_for_exit(timeout);
  if (code != -2) return code;
  kill_hard();
  return -1;
}

void ServerProcess::kill_hard() {
  if (!running()) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
}

TcpRelay::TcpRelay(int target_port) : target_port_(target_port) {
  listen_fd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  if (listen_fd_ < 0 || bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      listen(listen_fd_, 8) != 0 ||
      getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    throw std::runtime_error("TcpRelay: cannot listen on 127.0.0.1");
  }
  port_ = ntohs(a.sin_port);
  thread_ = std::thread([this] { run(); });
}

TcpRelay::~TcpRelay() {
  stop_ = true;
  thread_.join();
  ::close(listen_fd_);
}

void TcpRelay::run() {
  std::vector<std::pair<int, int>> pairs;  // (accepted, to the target)
  const auto connect_target = [&] {
    const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in t{};
    t.sin_family = AF_INET;
    t.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    t.sin_port = htons(static_cast<uint16_t>(target_port_));
    if (connect(fd, reinterpret_cast<sockaddr*>(&t), sizeof t) != 0) {
      ::close(fd);
      return -1;
    }
    return fd;
  };
  const auto pass = [](int from, int to) {  // false when `from` is done
    char buf[65536];
    const ssize_t n = read(from, buf, sizeof buf);
    for (ssize_t sent = 0; n > 0 && sent < n;) {
      const ssize_t w = write(to, buf + sent, static_cast<std::size_t>(n - sent));
      if (w <= 0) return false;
      sent += w;
    }
    return n > 0;
  };
  while (!stop_) {
    std::vector<pollfd> fds = {{listen_fd_, POLLIN, 0}};
    if (!frozen_) {
      for (const auto& [a, b] : pairs) {
        fds.push_back({a, POLLIN, 0});
        fds.push_back({b, POLLIN, 0});
      }
    }
    if (poll(fds.data(), fds.size(), 50) <= 0) continue;
    if (fds[0].revents & POLLIN) {
      const int a = accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
      const int b = a < 0 ? -1 : connect_target();
      if (b >= 0) {
        pairs.emplace_back(a, b);
      } else if (a >= 0) {
        ::close(a);
      }
      continue;  // fds no longer matches pairs
    }
    for (std::size_t k = 1; k < fds.size(); ++k) {
      if (!(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      auto& [a, b] = pairs[(k - 1) / 2];
      if (a < 0) continue;
      const bool from_a = (k - 1) % 2 == 0;
      if (!pass(from_a ? a : b, from_a ? b : a)) {
        ::close(a);
        ::close(b);
        a = b = -1;
      }
    }
    pairs.erase(
        std::remove_if(pairs.begin(), pairs.end(), [](const auto& p) { return p.first < 0; }),
        pairs.end());
  }
  for (const auto& [a, b] : pairs) {
    ::close(a);
    ::close(b);
  }
}

ProcessResult run_process(const std::vector<std::string>& argv) {
  int fd = -1;
  const pid_t pid = spawn(argv, &fd);
  ProcessResult r;
  char buf[4096];
  ssize_t n;
  while ((n = read(fd, buf, sizeof buf)) > 0) r.out.append(buf, static_cast<std::size_t>(n));
  close(fd);
  int status = 0;
  waitpid(pid, &status, 0);
  r.exit_code = exit_code_of(status);
  return r;
}

Mesh grid_mesh(int n) {
  Mesh m;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) m.nodes.emplace_back(double(i) / n, double(j) / n, 0.0);
  }
  const auto at = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return m;
}

std::vector<CurveSpec> line(const std::string& id, double y) {
  CurveSpec c;
  c.id = id;
  c.points = {Vec2(0.2, y), Vec2(0.8, y)};
  return {c};
}

std::vector<CurveSpec> circle(double cx, double cy, double radius, int points,
                              const std::string& id) {
  CurveSpec c;
  c.id = id;
  c.closed = true;
  for (int k = 0; k < points; ++k) {
    const double a = 2 * M_PI * k / points;
    c.points.emplace_back(cx + radius * std::cos(a), cy + radius * std::sin(a));
  }
  return {c};
}

v1::Mesh to_proto(const Mesh& mesh) {
  v1::Mesh m;
  for (const Vec3& p : mesh.nodes) {
    m.add_node_xyz(p.x());
    m.add_node_xyz(p.y());
    m.add_node_xyz(p.z());
  }
  for (const Triangle& t : mesh.triangles) m.mutable_triangles()->Add(t.begin(), t.end());
  return m;
}

v1::CurveSet to_proto(const std::vector<CurveSpec>& curves) {
  v1::CurveSet set;
  client::to_proto(curves, &set);
  return set;
}

std::unique_ptr<v1::AlignmentService::Stub> make_stub(const std::string& address,
                                                      int max_message_mb) {
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(max_message_mb * 1024 * 1024);
  args.SetMaxSendMessageSize(max_message_mb * 1024 * 1024);
  return v1::AlignmentService::NewStub(
      grpc::CreateCustomChannel(address, grpc::InsecureChannelCredentials(), args));
}

void set_deadline(grpc::ClientContext& ctx, std::chrono::seconds s) {
  ctx.set_deadline(std::chrono::system_clock::now() + s);
}

std::string create_session(v1::AlignmentService::Stub& stub, const Mesh& mesh) {
  grpc::ClientContext ctx;
  set_deadline(ctx);
  v1::CreateSessionRequest request;
  *request.mutable_mesh() = to_proto(mesh);
  v1::CreateSessionResponse response;
  const grpc::Status s = stub.CreateSession(&ctx, request, &response);
  EXPECT_TRUE(s.ok()) << s.error_message();
  return response.session_id();
}

v1::AlignRequest align_request(const std::string& session, const std::vector<CurveSpec>& curves,
                               long window, int iteration) {
  v1::AlignRequest request;
  request.set_session_id(session);
  *request.mutable_curves() = to_proto(curves);
  request.set_window(window);
  request.set_iteration(iteration);
  return request;
}

grpc::Status send(v1::AlignmentService::Stub& stub, const v1::AlignRequest& request,
                  v1::StepResult* result, std::chrono::milliseconds deadline) {
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + deadline);
  return stub.Align(&ctx, request, result);
}

grpc::Status align(v1::AlignmentService::Stub& stub, const std::string& session,
                   const std::vector<CurveSpec>& curves, long window, int iteration,
                   v1::StepResult* result, bool include_positions, bool include_total) {
  v1::AlignRequest request = align_request(session, curves, window, iteration);
  request.set_include_positions(include_positions);
  request.set_include_total(include_total);
  return send(stub, request, result);
}

::testing::AssertionResult aligned(v1::AlignmentService::Stub& stub, const std::string& session,
                                   const std::vector<CurveSpec>& curves, long window, int iteration,
                                   v1::StepResult* result, bool include_positions) {
  const grpc::Status s = align(stub, session, curves, window, iteration, result, include_positions);
  if (!s.ok()) {
    return ::testing::AssertionFailure()
           << "Align failed (" << s.error_code() << "): " << s.error_message();
  }
  if (result->status() != v1::StepResult::ALIGNED) {
    return ::testing::AssertionFailure()
           << "step " << v1::StepResult::Status_Name(result->status()) << ": " << result->message();
  }
  return ::testing::AssertionSuccess();
}

namespace {

using Stub = v1::AlignmentService::Stub;

// One unary call on a session with the test deadline: the request names only the session.
template <class Request, class Response>
grpc::Status call_on_session(Stub& stub,
                             grpc::Status (Stub::*call)(grpc::ClientContext*, const Request&,
                                                        Response*),
                             const std::string& session, Response* response) {
  grpc::ClientContext ctx;
  set_deadline(ctx);
  Request request;
  request.set_session_id(session);
  return (stub.*call)(&ctx, request, response);
}

}  // namespace

grpc::Status get_mesh_status(Stub& stub, const std::string& session) {
  v1::GetMeshResponse response;
  return call_on_session(stub, &Stub::GetMesh, session, &response);
}

v1::GetMeshResponse get_mesh(Stub& stub, const std::string& session) {
  v1::GetMeshResponse response;
  const grpc::Status s = call_on_session(stub, &Stub::GetMesh, session, &response);
  EXPECT_TRUE(s.ok()) << s.error_message();
  return response;
}

grpc::Status reset_session(Stub& stub, const std::string& session) {
  v1::ResetSessionResponse response;
  return call_on_session(stub, &Stub::ResetSession, session, &response);
}

grpc::Status close_session(Stub& stub, const std::string& session) {
  v1::CloseSessionResponse response;
  return call_on_session(stub, &Stub::CloseSession, session, &response);
}

v1::Frame frame(const std::string& session, long window, const std::vector<CurveSpec>& curves,
                bool include_positions) {
  v1::Frame f;
  f.set_session_id(session);
  f.set_window(window);
  f.set_include_positions(include_positions);
  *f.mutable_curves() = to_proto(curves);
  return f;
}

grpc::Status attach_stream(v1::AlignmentService::Stub& stub, const std::string& session,
                           long window) {
  TrackStream track(stub);
  track->Write(frame(session, window, circle(0.5, 0.5)));
  track->WritesDone();
  v1::StepResult ignored;
  while (track->Read(&ignored)) {
  }
  return track->Finish();
}

grpc::Status attach_when_free(v1::AlignmentService::Stub& stub, const std::string& session,
                              long window) {
  grpc::Status s;
  for (int i = 0; i < 100; ++i) {
    s = attach_stream(stub, session, window);
    if (s.error_code() != grpc::StatusCode::FAILED_PRECONDITION) break;
    std::this_thread::sleep_for(100ms);
  }
  return s;
}

TrackStream::TrackStream(v1::AlignmentService::Stub& stub) {
  set_deadline(ctx_);
  stream_ = stub.Track(&ctx_);
}

::testing::AssertionResult TrackStream::step(const v1::Frame& frame, v1::StepResult* result) {
  if (!stream_->Write(frame)) return ::testing::AssertionFailure() << "the frame was not written";
  if (!stream_->Read(result)) return ::testing::AssertionFailure() << "no reply to the frame";
  return ::testing::AssertionSuccess();
}

grpc::Status TrackStream::finish() {
  stream_->WritesDone();
  return stream_->Finish();
}

std::vector<double> xyz_of(const Mesh& mesh) {
  std::vector<double> xyz;
  for (const Vec3& p : mesh.nodes) xyz.insert(xyz.end(), {p.x(), p.y(), p.z()});
  return xyz;
}

std::vector<double> to_vector(const google::protobuf::RepeatedField<double>& f) {
  return std::vector<double>(f.begin(), f.end());
}

std::vector<double> apply_step(const std::vector<double>& base, const v1::StepResult& result) {
  std::vector<double> p = base;
  for (int k = 0; k < result.moved_nodes_size(); ++k) {
    for (int c = 0; c < 3; ++c) p[3 * result.moved_nodes(k) + c] += result.displacement(3 * k + c);
  }
  return p;
}

double relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double scale = 1, diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    scale = std::max(scale, std::abs(b[i]));
    diff = std::max(diff, std::abs(a[i] - b[i]));
  }
  return diff / scale;
}

}  // namespace ralign::test
