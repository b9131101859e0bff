// The server_request body: the real handlers of ralign-server (Service),
// called in-process with a decoded CreateSessionRequest and Align requests.
#include <spdlog/spdlog.h>

#include <cmath>

#include "fuzz_bodies.hpp"
#include "server_input.pb.h"
#include "service.hpp"
#include "session_store.hpp"

namespace ralign::fuzz {

namespace {

constexpr int kMaxSteps = 4;

void require(bool ok, const std::string& what) {
  if (!ok) throw PropertyFailure(what);
}

// A refusal must name bad input or a limit; INTERNAL or UNKNOWN is a bug.
bool accepted(const grpc::Status& s, const char* rpc) {
  if (s.ok()) return true;
  const auto c = s.error_code();
  require(c == grpc::StatusCode::INVALID_ARGUMENT || c == grpc::StatusCode::RESOURCE_EXHAUSTED,
          std::string(rpc) + " failed with code " + std::to_string(c) + ": " + s.error_message());
  return false;
}

bool all_finite(const google::protobuf::RepeatedField<double>& v) {
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

void check_step(const v1::StepResult& r, int nodes) {
  require(r.moved_nodes_size() * 3 == r.displacement_size(), "3 displacements a moved node");
  int last = -1;
  for (int v : r.moved_nodes()) {
    require(v > last && v < nodes, "moved nodes ascending and in range");
    last = v;
  }
  require(all_finite(r.displacement()), "finite displacements");
  require(r.positions_size() == 0 || r.positions_size() == 3 * nodes, "positions of every node");
  require(all_finite(r.positions()), "finite positions");
}

void align(server::Service& service, v1::AlignRequest request, const std::string& id, int nodes) {
  request.set_session_id(id);
  grpc::ServerContext ctx;
  v1::StepResult result;
  if (accepted(service.Align(&ctx, &request, &result), "Align")) check_step(result, nodes);
}

}  // namespace

void server_request_input(std::string_view bytes) {
  static const bool quiet = [] {
    spdlog::set_level(spdlog::level::off);
    return true;
  }();
  (void)quiet;
  fuzz::ServerInput in;
  if (!in.ParseFromArray(bytes.data(), static_cast<int>(bytes.size()))) return;
  // The number of sweeps is the client's to choose; bounded here so that a
  // timeout of the fuzzer means a hang, not a big request.
  v1::Options* o = in.mutable_create()->mutable_options();
  if (o->max_iterations() > 8) o->set_max_iterations(8);

  server::Limits limits;
  limits.max_sessions = 2;
  limits.max_nodes = 4000;
  limits.idle_timeout = std::chrono::seconds(0);
  server::SessionStore store(limits);
  server::Service service(store);
  grpc::ServerContext ctx;
  v1::CreateSessionResponse created;
  if (!accepted(service.CreateSession(&ctx, &in.create(), &created), "CreateSession")) return;
  const std::string& id = created.session_id();
  const int nodes = created.summary().nodes();
  for (int k = 0; k < in.steps_size() && k < kMaxSteps; ++k) align(service, in.steps(k), id, nodes);
  if (in.reset()) {
    v1::ResetSessionRequest reset;
    reset.set_session_id(id);
    v1::ResetSessionResponse done;
    require(service.ResetSession(&ctx, &reset, &done).ok(), "ResetSession of a live session");
    if (in.steps_size() > 0) align(service, in.steps(0), id, nodes);
  }
  v1::GetMeshRequest get;
  get.set_session_id(id);
  v1::GetMeshResponse mesh;
  require(service.GetMesh(&ctx, &get, &mesh).ok(), "GetMesh of a live session");
  require(mesh.current_xyz_size() == 3 * nodes && mesh.reference_xyz_size() == 3 * nodes,
          "GetMesh gives every node");
  require(all_finite(mesh.current_xyz()), "finite current positions");
}

}  // namespace ralign::fuzz
