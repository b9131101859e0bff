// Shared pieces of the service tests: the real ralign-server as a child
// process, a test mesh and test curves, and small RPC helpers.
#pragma once

#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>
#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "ralign/curve_spec.hpp"
#include "ralign/mesh.hpp"
#include "ralign/v1/ralign.grpc.pb.h"

namespace ralign::test {

// A new, empty directory under the system's temporary directory, removed
// with everything in it by the destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// ralign-server started with `--listen 127.0.0.1:0 args...`; the constructor
// returns once the server printed its port. Unless args name a --state-dir,
// the server gets a state directory of its own, removed with it, so that no
// test sees another's sessions.
class ServerProcess {
 public:
  explicit ServerProcess(std::vector<std::string> args = {},
                         const std::string& listen = "127.0.0.1:0");
  ~ServerProcess();  // terminate() if still running
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  const std::string& address() const { return address_; }
  int port() const { return port_; }
  // The --metrics-listen port, when the server was given one (0 otherwise).
  int metrics_port() const { return metrics_port_; }
  pid_t pid() const { return pid_; }
  bool running() const { return pid_ > 0; }
  // SIGTERM, then wait (SIGKILL after the timeout). Returns the exit code,
  // 128 + signal for a signal, -1 when it had to be killed.
  int terminate(std::chrono::seconds timeout = std::chrono::seconds(20));
  // SIGKILL and reap.
  void kill_hard();

 private:
  int wait_for_exit(std::chrono::milliseconds timeout);

  std::unique_ptr<TempDir> own_state_;
  pid_t pid_ = -1;
  int stdout_fd_ = -1;
  std::string address_;
  int port_ = 0;
  int metrics_port_ = 0;
};

// A TCP relay from a port of 127.0.0.1 to a port of 127.0.0.1 that can be
// frozen: it then passes no byte either way but keeps its connections
// open, as a network that drops everything silently does (a half-open
// connection: neither end is told).
class TcpRelay {
 public:
  explicit TcpRelay(int target_port);
  ~TcpRelay();
  TcpRelay(const TcpRelay&) = delete;
  TcpRelay& operator=(const TcpRelay&) = delete;
  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }
  void freeze() { frozen_ = true; }

 private:
  void run();

  int target_port_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> frozen_{false}, stop_{false};
  std::thread thread_;
};

// Runs a program to its end; returns its exit code and its stdout.
struct ProcessResult {
  int exit_code = -1;
  std::string out;
};
ProcessResult run_process(const std::vector<std::string>& argv);

// n x n squares over [0,1]^2, each split along its lower-left to upper-right
// diagonal: (n+1)^2 nodes, 2 n^2 right triangles, node (i, j) at index
// j (n+1) + i.
Mesh grid_mesh(int n);
// An open straight curve from (0.2, y) to (0.8, y).
std::vector<CurveSpec> line(const std::string& id, double y);
// A closed curve of `points` points on a circle.
std::vector<CurveSpec> circle(double cx, double cy, double radius = 0.25, int points = 24,
                              const std::string& id = "circle");

v1::Mesh to_proto(const Mesh& mesh);
v1::CurveSet to_proto(const std::vector<CurveSpec>& curves);

std::unique_ptr<v1::AlignmentService::Stub> make_stub(const std::string& address,
                                                      int max_message_mb = 256);
// Deadline for test calls: generous, so a slow machine does not fail a test.
void set_deadline(grpc::ClientContext& ctx, std::chrono::seconds s = std::chrono::seconds(120));

// CreateSession on a mesh; fails the test on error.
std::string create_session(v1::AlignmentService::Stub& stub, const Mesh& mesh);
// The request of one step; callers set the rest (converged, expect_base_commit, ...).
v1::AlignRequest align_request(const std::string& session, const std::vector<CurveSpec>& curves,
                               long window, int iteration);
// One Align call with the test deadline, or the one given.
grpc::Status send(v1::AlignmentService::Stub& stub, const v1::AlignRequest& request,
                  v1::StepResult* result,
                  std::chrono::milliseconds deadline = std::chrono::seconds(120));
// One Align call.
grpc::Status align(v1::AlignmentService::Stub& stub, const std::string& session,
                   const std::vector<CurveSpec>& curves, long window, int iteration,
                   v1::StepResult* result, bool include_positions = false,
                   bool include_total = false);
// align() that also wants the step ALIGNED; a failure gives the call's error or the step's
// status and message.
::testing::AssertionResult aligned(v1::AlignmentService::Stub& stub, const std::string& session,
                                   const std::vector<CurveSpec>& curves, long window, int iteration,
                                   v1::StepResult* result, bool include_positions = false);
v1::GetMeshResponse get_mesh(v1::AlignmentService::Stub& stub, const std::string& session);
// The bare statuses of GetMesh, ResetSession and CloseSession, for tests that expect them to
// fail (get_mesh above fails the test unless the call succeeds).
grpc::Status get_mesh_status(v1::AlignmentService::Stub& stub, const std::string& session);
grpc::Status reset_session(v1::AlignmentService::Stub& stub, const std::string& session);
grpc::Status close_session(v1::AlignmentService::Stub& stub, const std::string& session);

// A Track frame. session_id and window are plain proto3 fields: "" and 0 are the same as
// leaving them out, as frames after the first may.
v1::Frame frame(const std::string& session, long window, const std::vector<CurveSpec>& curves,
                bool include_positions = false);

// A Track stream of one frame (window `window`, a circle) on the session:
// OK when the session took the stream, FAILED_PRECONDITION while another
// stream holds it.
grpc::Status attach_stream(v1::AlignmentService::Stub& stub, const std::string& session,
                           long window);
// attach_stream again while another stream holds the session, for up to
// 10 s: the status of the first attempt that did not find it held.
grpc::Status attach_when_free(v1::AlignmentService::Stub& stub, const std::string& session,
                              long window);

// A Track stream with the test deadline. It owns its context, which gRPC needs to outlive
// the stream.
class TrackStream {
 public:
  using Stream = grpc::ClientReaderWriterInterface<v1::Frame, v1::StepResult>;

  explicit TrackStream(v1::AlignmentService::Stub& stub);
  Stream* operator->() const { return stream_.get(); }
  grpc::ClientContext& context() { return ctx_; }
  // Writes one frame and reads its reply; a failure says which of the two did not happen.
  ::testing::AssertionResult step(const v1::Frame& frame, v1::StepResult* result);
  // WritesDone, then the final status.
  grpc::Status finish();

 private:
  grpc::ClientContext ctx_;
  std::unique_ptr<Stream> stream_;
};

std::vector<double> xyz_of(const Mesh& mesh);
std::vector<double> to_vector(const google::protobuf::RepeatedField<double>& f);
// base + the result's sparse displacements.
std::vector<double> apply_step(const std::vector<double>& base, const v1::StepResult& result);
// max |a - b| / max(1, max |b|); infinity when the sizes differ.
double relative_difference(const std::vector<double>& a, const std::vector<double>& b);

// A fresh server per test, with the arguments the test asks for.
class ServiceTest : public ::testing::Test {
 protected:
  virtual std::vector<std::string> server_args() const { return {}; }
  void SetUp() override {
    server_ = std::make_unique<ServerProcess>(server_args());
    stub_ = make_stub(server_->address());
  }
  void TearDown() override {
    if (server_ && server_->running()) {
      EXPECT_EQ(server_->terminate(), 0);
    }
  }

  std::unique_ptr<ServerProcess> server_;
  std::unique_ptr<v1::AlignmentService::Stub> stub_;
};

}  // namespace ralign::test
