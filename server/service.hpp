// The ralign.v1.AlignmentService handlers. Each handler reads its request,
// makes the core calls through a Session, and writes the answer; errors are
// turned into gRPC statuses at the handler boundary (guarded()), so no input
// can bring the server down.
#pragma once

#include <grpcpp/grpcpp.h>

#include <atomic>
#include <chrono>

#include "metrics.hpp"
#include "ralign/io/mesh_io.hpp"
#include "ralign/v1/ralign.grpc.pb.h"
#include "security.hpp"
#include "session_store.hpp"

namespace ralign::server {

class Service final : public v1::AlignmentService::Service {
 public:
  // `auth` checks every call (security.hpp); the default lets every call in.
  // `metrics`, when given, counts and times the steps.
  explicit Service(SessionStore& store, Authenticator auth = {}, Metrics* metrics = nullptr)
      : store_(store), auth_(std::move(auth)), metrics_(metrics) {}

  grpc::Status CreateSession(grpc::ServerContext* context, const v1::CreateSessionRequest* request,
                             v1::CreateSessionResponse* response) override;
  grpc::Status CreateSessionStream(grpc::ServerContext* context,
                                   grpc::ServerReader<v1::CreateSessionRequest>* reader,
                                   v1::CreateSessionResponse* response) override;
  grpc::Status Align(grpc::ServerContext* context, const v1::AlignRequest* request,
                     v1::StepResult* response) override;
  grpc::Status Track(grpc::ServerContext* context,
                     grpc::ServerReaderWriter<v1::StepResult, v1::Frame>* stream) override;
  grpc::Status GetMesh(grpc::ServerContext* context, const v1::GetMeshRequest* request,
                       v1::GetMeshResponse* response) override;
  grpc::Status GetMeshStream(grpc::ServerContext* context, const v1::GetMeshRequest* request,
                             grpc::ServerWriter<v1::GetMeshResponse>* writer) override;
  grpc::Status ResetSession(grpc::ServerContext* context, const v1::ResetSessionRequest* request,
                            v1::ResetSessionResponse* response) override;
  grpc::Status CloseSession(grpc::ServerContext* context, const v1::CloseSessionRequest* request,
                            v1::CloseSessionResponse* response) override;

  // Graceful shutdown, first half: new steps are refused (UNAVAILABLE) and
  // Track streams end after the step they are in. Returns once no step is
  // running, or false after `grace`. The caller then shuts the gRPC server
  // down, which cancels streams idle between frames.
  bool drain(std::chrono::milliseconds grace);
  bool draining() const { return draining_.load(); }

 private:
  friend class StepInFlight;
  // One frame of a Track stream: a bad frame is a REJECTED result; throws
  // Cancelled only, when the stream is cancelled during the step.
  v1::StepResult track_step(Session& session, const v1::Frame& frame, const StopCheck& stop);
  // Session::step, counted and timed in metrics_.
  StepOutcome counted_step(Session& session, const StepRequest& request, const StopCheck& stop);
  // The session `id` if `caller` may use it; SessionNotFound otherwise.
  // InputError when the call's x-ralign-session header names another
  // session (a proxy would have routed it by that one).
  // `confirm` false: for a step, which confirms the lease afterwards
  // (SessionStore::held_after), one round trip to a shared store fewer.
  std::shared_ptr<Session> session_of(const grpc::ServerContext& context, const Caller& caller,
                                      const std::string& id, bool confirm = true);
  // Opens a session on a mesh read from a request, fills the response.
  void open_session(io::ReadResult read, const AlignOptions& options, const Caller& caller,
                    const std::string& id, v1::CreateSessionResponse* response);

  SessionStore& store_;
  const Authenticator auth_;
  Metrics* const metrics_;
  std::atomic<bool> draining_{false};
  std::atomic<int> steps_in_flight_{0};
};

}  // namespace ralign::server
