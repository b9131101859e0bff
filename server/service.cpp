#include "service.hpp"

#include <spdlog/spdlog.h>

#include <exception>
#include <new>
#include <optional>
#include <thread>

#include "convert.hpp"
#include "ralign/errors.hpp"

namespace ralign::server {

namespace {

// Thrown when a step is asked for while the server drains.
struct ShuttingDown {};

// Largest run of numbers in one GetMeshStream message.
constexpr std::size_t kMeshPartBytes = 1 << 20;

// Runs a handler body and maps what it throws to a status.
template <class Body>
grpc::Status guarded(const char* rpc, const grpc::ServerContext& context, Body&& body) {
  try {
    return body();
  } catch (const ShuttingDown&) {
    return grpc::Status(grpc::StatusCode::UNAVAILABLE, "the server is shutting down");
  } catch (const Unauthenticated& e) {
    return grpc::Status(grpc::StatusCode::UNAUTHENTICATED, e.what());
  } catch (const SessionNotFound& e) {
    return grpc::Status(grpc::StatusCode::NOT_FOUND, e.what());
  } catch (const SessionExists& e) {
    return grpc::Status(grpc::StatusCode::ALREADY_EXISTS, e.what());
  } catch (const StoreUnavailable& e) {
    spdlog::warn("{}: {}", rpc, e.what());
    return grpc::Status(grpc::StatusCode::UNAVAILABLE, e.what());
  } catch (const LeaseLost& e) {
    spdlog::info("{}: {}", rpc, e.what());
    return grpc::Status(grpc::StatusCode::UNAVAILABLE, e.what());
  } catch (const LimitError& e) {
    spdlog::warn("{}: {}", rpc, e.what());
    return grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED, e.what());
  } catch (const InputError& e) {
    spdlog::debug("{}: {}", rpc, e.what());
    return grpc::Status(grpc::StatusCode::INVALID_ARGUMENT, e.what());
  } catch (const BaseMismatch& e) {
    spdlog::debug("{}: {}", rpc, e.what());
    return grpc::Status(grpc::StatusCode::ABORTED, e.what());
  } catch (const Cancelled& e) {
    spdlog::debug("{}: {}", rpc, e.what());
    const bool late = std::chrono::system_clock::now() > context.deadline();
    return grpc::Status(late ? grpc::StatusCode::DEADLINE_EXCEEDED : grpc::StatusCode::CANCELLED,
                        std::string(e.what()) + (late ? ": the call's deadline passed" : "") +
                            "; the session is unchanged");
  } catch (const std::bad_alloc&) {
    spdlog::error("{}: out of memory", rpc);
    return grpc::Status(grpc::StatusCode::RESOURCE_EXHAUSTED, "out of memory");
  } catch (const std::exception& e) {
    spdlog::error("{}: internal error: {}", rpc, e.what());
    return grpc::Status(grpc::StatusCode::INTERNAL, std::string("internal error: ") + e.what());
  } catch (...) {
    spdlog::error("{}: internal error of unknown type", rpc);
    return grpc::Status(grpc::StatusCode::INTERNAL, "internal error");
  }
}

// True once the caller no longer wants the answer: the call is cancelled
// (which a passed deadline also does) or its deadline has passed.
StopCheck stop_check(const grpc::ServerContext& context) {
  return [&context] {
    return context.IsCancelled() || std::chrono::system_clock::now() > context.deadline();
  };
}

// Holds the one Track stream a session may have.
class StreamLease {
 public:
  StreamLease(Session& s, grpc::ServerContext& context)
      : session_(s), held_(s.begin_stream([&context] { context.TryCancel(); })) {}
  ~StreamLease() {
    if (held_) session_.end_stream();
  }
  bool held() const { return held_; }

 private:
  Session& session_;
  bool held_;
};

}  // namespace

// Counts a step while it runs; refuses to start one once draining.
class StepInFlight {
 public:
  explicit StepInFlight(Service& s) : service_(s) {
    ++service_.steps_in_flight_;
    if (service_.draining_) {
      --service_.steps_in_flight_;
      throw ShuttingDown{};
    }
  }
  ~StepInFlight() { --service_.steps_in_flight_; }
  StepInFlight(const StepInFlight&) = delete;
  StepInFlight& operator=(const StepInFlight&) = delete;

 private:
  Service& service_;
};

namespace {

// AlignRequest and Frame carry the same step.
template <class Message>
StepRequest to_step(const Message& m) {
  StepRequest r{m.window(),   m.iteration(),        m.converged(), to_curves(m.curves()),
                std::nullopt, m.include_positions()};
  if (m.has_expect_base_commit()) r.expect_base_commit = m.expect_base_commit();
  return r;
}

void log_step(const Session& s, const StepOutcome& o, long window, int iteration) {
  spdlog::debug("session {} window {} iteration {}: {}{} in {:.3f} s ({} sweeps)", s.id(), window,
                iteration, to_string(o.report.status), o.committed ? ", committed" : "",
                o.report.seconds, o.report.iterations);
}

}  // namespace

std::shared_ptr<Session> Service::session_of(const grpc::ServerContext& context,
                                             const Caller& caller, const std::string& id,
                                             bool confirm) {
  const auto& headers = context.client_metadata();
  const auto routed = headers.find("x-ralign-session");
  if (routed == headers.end()) {
    if (metrics_) metrics_->unrouted();
  } else if (std::string_view(routed->second.data(), routed->second.size()) != id) {
    throw InputError("the x-ralign-session header names session '" +
                     std::string(routed->second.data(), routed->second.size()).substr(0, 64) +
                     "', the request '" + id + "'");
  }
  auto session = store_.acquire(id, confirm);
  // Another token's session looks exactly like one that does not exist.
  if (auth_.tokens_on() && session->owner() != caller.owner) {
    throw SessionNotFound("no session '" + id + "'");
  }
  return session;
}

void Service::open_session(io::ReadResult read, const AlignOptions& options, const Caller& caller,
                           const std::string& id, v1::CreateSessionResponse* response) {
  store_.check_room(read.mesh.num_nodes(), read.mesh.num_triangles());
  // The Aligner orients the mesh; the triangles as given tell how many it flipped.
  const std::vector<Triangle> given = read.mesh.triangles;
  auto session = store_.create(std::move(read.mesh), options, caller.owner, id);
  fill_summary(session->reference(),
               read.flipped + count_flipped(given, session->reference().triangles), read.warnings,
               response->mutable_summary());
  response->set_session_id(session->id());
  response->set_memory_estimate_bytes(session->memory_estimate());
  spdlog::info("session {} created{}: {} nodes, {} triangles, about {} MiB ({} sessions)",
               session->id(), caller.name.empty() ? "" : " by " + caller.name,
               response->summary().nodes(), response->summary().triangles(),
               session->memory_estimate() >> 20, store_.size());
}

grpc::Status Service::CreateSession(grpc::ServerContext* context,
                                    const v1::CreateSessionRequest* request,
                                    v1::CreateSessionResponse* response) {
  return guarded("CreateSession", *context, [&] {
    const Caller caller = auth_.caller(*context);
    StepInFlight in_flight(*this);
    const AlignOptions options = to_options(request->options());
    const std::string id = chosen_session_id(request->session_id());
    io::ReadResult read;
    switch (request->source_case()) {
      case v1::CreateSessionRequest::kMesh:
        store_.check_room(request->mesh().node_xyz_size() / 3,
                          request->mesh().triangles_size() / 3);
        read = to_mesh(request->mesh());
        break;
      case v1::CreateSessionRequest::kFile:
        store_.check_room(0, 0);
        read = to_mesh(request->file());
        break;
      default:
        throw InputError("CreateSession needs a mesh or a mesh file");
    }
    open_session(std::move(read), options, caller, id, response);
    return grpc::Status::OK;
  });
}

grpc::Status Service::CreateSessionStream(grpc::ServerContext* context,
                                          grpc::ServerReader<v1::CreateSessionRequest>* reader,
                                          v1::CreateSessionResponse* response) {
  return guarded("CreateSessionStream", *context, [&] {
    const Caller caller = auth_.caller(*context);
    StepInFlight in_flight(*this);
    MeshUpload upload;
    v1::CreateSessionRequest part;
    while (reader->Read(&part)) {
      upload.add(part);
      // Refused as soon as it is too big.
      store_.check_room(upload.nodes(), upload.triangles());
      if (upload.file_bytes() > 0) store_.check_file_room(upload.file_bytes());
    }
    if (context->IsCancelled()) throw Cancelled("upload cancelled");
    open_session(upload.finish(), upload.options(), caller, upload.session_id(), response);
    return grpc::Status::OK;
  });
}

grpc::Status Service::Align(grpc::ServerContext* context, const v1::AlignRequest* request,
                            v1::StepResult* response) {
  return guarded("Align", *context, [&] {
    const Caller caller = auth_.caller(*context);
    StepInFlight in_flight(*this);
    // The lease is confirmed by the step's own fenced write, or after it
    // (held_after). A copy found stale that way is let go and the session
    // loaded again from the store, once: this replica was called for it.
    std::shared_ptr<Session> session;
    std::optional<StepOutcome> done;
    for (bool again = false; !done; again = true) {
      session = session_of(*context, caller, request->session_id(), again);
      const WindowState before = session->marks();
      try {
        done = counted_step(*session, to_step(*request), stop_check(*context));
        store_.held_after(*session, before);
      } catch (const LeaseLost&) {
        if (again) throw;
        done.reset();
      } catch (const InputError&) {  // refused: only by a copy that still holds the lease
        if (again || store_.confirm_or_let_go(*session)) throw;
      } catch (const BaseMismatch&) {
        if (again || store_.confirm_or_let_go(*session)) throw;
      }
    }
    const StepOutcome& outcome = *done;
    log_step(*session, outcome, request->window(), request->iteration());
    response->set_window(request->window());
    response->set_iteration(request->iteration());
    response->set_time(request->time());
    fill_step_result(outcome, session->reference_positions(),
                     {request->include_positions(), request->include_total(),
                      request->include_moved_positions()},
                     response);
    return grpc::Status::OK;
  });
}

grpc::Status Service::Track(grpc::ServerContext* context,
                            grpc::ServerReaderWriter<v1::StepResult, v1::Frame>* stream) {
  return guarded("Track", *context, [&] {
    const Caller caller = auth_.caller(*context);
    v1::Frame frame;
    if (!stream->Read(&frame)) return grpc::Status::OK;  // an empty stream
    if (frame.session_id().empty()) throw InputError("the first frame must name a session");
    auto session = session_of(*context, caller, frame.session_id(), false);
    StreamLease lease(*session, *context);
    if (!lease.held()) {
      return grpc::Status(grpc::StatusCode::FAILED_PRECONDITION,
                          "session " + session->id() + " already has a Track stream");
    }
    spdlog::debug("session {}: Track stream from {}", session->id(), context->peer());
    const StopCheck stop = stop_check(*context);
    do {
      if (session->closed()) {
        return grpc::Status(grpc::StatusCode::NOT_FOUND,
                            "session " + session->id() + " was closed");
      }
      const WindowState before = session->marks();
      std::optional<StepInFlight> in_flight;  // this frame's step
      try {
        in_flight.emplace(*this);
      } catch (const ShuttingDown&) {
        break;
      }
      session->stream_activity(true);
      const v1::StepResult result = track_step(*session, frame, stop);
      // Shared store: a stream whose session another replica took over ends
      // (LeaseLost: UNAVAILABLE), the step's answer unsent; the client's next
      // stream reaches the replica that serves it.
      store_.held_after(*session, before);
      if (!stream->Write(result)) break;  // the client is gone
      session->stream_activity(false);
    } while (stream->Read(&frame));
    if (draining_) throw ShuttingDown{};
    if (context->IsCancelled()) throw Cancelled("Track stream cancelled");
    return grpc::Status::OK;
  });
}

v1::StepResult Service::track_step(Session& session, const v1::Frame& frame,
                                   const StopCheck& stop) {
  v1::StepResult result;
  result.set_window(frame.window());
  result.set_iteration(frame.iteration());
  result.set_time(frame.time());
  result.set_base(v1::StepResult::COMMITTED);
  const auto reject = [&](const std::string& why) {
    const WindowState marks = session.marks();
    result.set_status(v1::StepResult::REJECTED);
    result.set_message(why);
    // The figures of the mesh the refused frame leaves.
    const QualitySummary left = session.current_quality();
    fill_quality(left, result.mutable_report()->mutable_quality_before());
    fill_quality(left, result.mutable_report()->mutable_quality_after());
    result.set_session_window(marks.window.value_or(-1));
    result.set_base_window(marks.committed_window);
    result.set_base_commit(marks.commit);
    result.set_commit(marks.commit);
  };
  if (!frame.session_id().empty() && frame.session_id() != session.id()) {
    reject("frame names session " + frame.session_id() + ", this stream is for " + session.id());
    return result;
  }
  try {
    const StepOutcome outcome = counted_step(session, to_step(frame), stop);
    log_step(session, outcome, frame.window(), frame.iteration());
    fill_step_result(
        outcome, session.reference_positions(),
        {frame.include_positions(), frame.include_total(), frame.include_moved_positions()},
        &result);
  } catch (const Cancelled&) {
    throw;  // the stream is over
  } catch (const LeaseLost&) {
    throw;  // the stream is over too: another replica serves the session
  } catch (const InputError& e) {
    reject(e.what());
  } catch (const BaseMismatch& e) {
    reject(e.what());
  } catch (const std::exception& e) {
    spdlog::error("Track: session {}: internal error: {}", session.id(), e.what());
    reject(std::string("internal error: ") + e.what());
  }
  return result;
}

StepOutcome Service::counted_step(Session& session, const StepRequest& request,
                                  const StopCheck& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto ended = [&](StepEnd end) {
    if (metrics_) {
      metrics_->step_ended(
          end, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  };
  try {
    StepOutcome outcome = session.step(request, stop);
    if (metrics_) {
      metrics_->step(outcome.report,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return outcome;
  } catch (const InputError&) {
    ended(StepEnd::Refused);
    throw;
  } catch (const BaseMismatch&) {
    ended(StepEnd::Refused);
    throw;
  } catch (const Cancelled&) {
    ended(StepEnd::Cancelled);
    throw;
  } catch (const LeaseLost&) {  // this copy is stale: the next call loads the session again
    ended(StepEnd::Failed);
    store_.let_go(session);
    throw;
  } catch (...) {
    ended(StepEnd::Failed);
    throw;
  }
}

bool Service::drain(std::chrono::milliseconds grace) {
  draining_ = true;
  const auto until = std::chrono::steady_clock::now() + grace;
  while (steps_in_flight_ > 0) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

grpc::Status Service::GetMesh(grpc::ServerContext* context, const v1::GetMeshRequest* request,
                              v1::GetMeshResponse* response) {
  return guarded("GetMesh", *context, [&] {
    const ArraySelection arrays = to_selection(*request);
    fill_mesh(session_of(*context, auth_.caller(*context), request->session_id())->snapshot(arrays),
              response);
    return grpc::Status::OK;
  });
}

grpc::Status Service::GetMeshStream(grpc::ServerContext* context, const v1::GetMeshRequest* request,
                                    grpc::ServerWriter<v1::GetMeshResponse>* writer) {
  return guarded("GetMeshStream", *context, [&] {
    const ArraySelection arrays = to_selection(*request);
    const MeshSnapshot snapshot =
        session_of(*context, auth_.caller(*context), request->session_id())->snapshot(arrays);
    bool sent = true;
    send_mesh_parts(snapshot, kMeshPartBytes,
                    [&](const v1::GetMeshResponse& part) { return sent = writer->Write(part); });
    if (!sent) throw Cancelled("GetMeshStream: the client went away");
    return grpc::Status::OK;
  });
}

grpc::Status Service::ResetSession(grpc::ServerContext* context,
                                   const v1::ResetSessionRequest* request,
                                   v1::ResetSessionResponse*) {
  return guarded("ResetSession", *context, [&] {
    session_of(*context, auth_.caller(*context), request->session_id())->reset();
    return grpc::Status::OK;
  });
}

grpc::Status Service::CloseSession(grpc::ServerContext* context,
                                   const v1::CloseSessionRequest* request,
                                   v1::CloseSessionResponse*) {
  return guarded("CloseSession", *context, [&] {
    session_of(*context, auth_.caller(*context), request->session_id());
    store_.close(request->session_id());
    spdlog::info("session {} closed ({} sessions)", request->session_id(), store_.size());
    return grpc::Status::OK;
  });
}

}  // namespace ralign::server
