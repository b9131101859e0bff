// Every RPC of ralign.v1.AlignmentService once, health and reflection.
#include <set>

#include "grpc/health/v1/health.grpc.pb.h"
#include "grpc/reflection/v1alpha/reflection.grpc.pb.h"
#include "ralign/client.hpp"
#include "ralign/io/mesh_io.hpp"
#include "support.hpp"

namespace ralign::test {
namespace {

using RpcTest = ServiceTest;

TEST_F(RpcTest, CreateSessionFromArrays) {
  const Mesh mesh = grid_mesh(10);
  grpc::ClientContext ctx;
  set_deadline(ctx);
  v1::CreateSessionRequest request;
  *request.mutable_mesh() = to_proto(mesh);
  v1::CreateSessionResponse response;
  ASSERT_TRUE(stub_->CreateSession(&ctx, request, &response).ok());
  EXPECT_EQ(response.session_id().size(), 32u);
  EXPECT_EQ(response.session_id().find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(response.summary().nodes(), 121);
  EXPECT_EQ(response.summary().triangles(), 200);
  EXPECT_EQ(response.summary().inverted(), 0);
  EXPECT_EQ(response.summary().flipped(), 0);
  EXPECT_NEAR(response.summary().min_quality(), 0.866, 1e-3);  // right isosceles triangles
  EXPECT_NEAR(response.summary().mean_quality(), 0.866, 1e-3);
}

TEST_F(RpcTest, SessionIdsDiffer) {
  const Mesh mesh = grid_mesh(4);
  std::set<std::string> ids;
  for (int i = 0; i < 8; ++i) ids.insert(create_session(*stub_, mesh));
  EXPECT_EQ(ids.size(), 8u);
}

TEST_F(RpcTest, CreateSessionFromEveryFileFormat) {
  const Mesh mesh = grid_mesh(6);
  const std::pair<io::MeshFormat, std::string> formats[] = {{io::MeshFormat::Gmsh, "msh"},
                                                            {io::MeshFormat::Vtk, "vtk"},
                                                            {io::MeshFormat::Vtu, "VTU"},
                                                            {io::MeshFormat::Obj, "obj"},
                                                            {io::MeshFormat::Off, "off"}};
  for (const auto& [format, name] : formats) {
    grpc::ClientContext ctx;
    set_deadline(ctx);
    v1::CreateSessionRequest request;
    request.mutable_file()->set_content(io::format_mesh(mesh, format));
    request.mutable_file()->set_format(name);
    v1::CreateSessionResponse response;
    const grpc::Status s = stub_->CreateSession(&ctx, request, &response);
    ASSERT_TRUE(s.ok()) << name << ": " << s.error_message();
    EXPECT_EQ(response.summary().nodes(), 49) << name;
    EXPECT_EQ(response.summary().triangles(), 72) << name;
    const v1::GetMeshResponse got = get_mesh(*stub_, response.session_id());
    EXPECT_EQ(to_vector(got.reference_xyz()), xyz_of(mesh)) << name << ": node order kept";
  }
}

TEST_F(RpcTest, AlignAlignsACircle) {
  const std::string id = create_session(*stub_, grid_mesh(20));
  v1::StepResult r;
  ASSERT_TRUE(align(*stub_, id, circle(0.5, 0.5), 0, 0, &r).ok());
  EXPECT_EQ(r.status(), v1::StepResult::ALIGNED) << r.message();
  EXPECT_EQ(r.base(), v1::StepResult::COMMITTED);
  EXPECT_EQ(r.window(), 0);
  EXPECT_EQ(r.session_window(), 0);
  ASSERT_EQ(r.report().curves_size(), 1);
  EXPECT_EQ(r.report().curves(0).id(), "circle");
  EXPECT_DOUBLE_EQ(r.report().curves(0).coverage(), 1.0);
  EXPECT_EQ(r.report().curves(0).gaps_size(), 0);
  EXPECT_GT(r.report().curves(0).nodes_on_curve(), 0);
  EXPECT_EQ(r.report().quality_after().inverted(), 0);
  EXPECT_GT(r.moved_nodes_size(), 0);
  EXPECT_EQ(r.displacement_size(), 3 * r.moved_nodes_size());
  EXPECT_EQ(r.positions_size(), 0);           // not asked for
  EXPECT_EQ(r.total_displacement_size(), 0);  // not asked for
}

TEST_F(RpcTest, AlignReturnsPositionsAndTotals) {
  const Mesh mesh = grid_mesh(20);
  const std::string id = create_session(*stub_, mesh);
  v1::StepResult r0, r1;
  ASSERT_TRUE(align(*stub_, id, circle(0.5, 0.5), 0, 0, &r0, true, true).ok());
  ASSERT_TRUE(align(*stub_, id, circle(0.52, 0.5), 1, 0, &r1, true, true).ok());
  ASSERT_EQ(r1.status(), v1::StepResult::ALIGNED);
  const std::vector<double> reference = xyz_of(mesh);
  const std::vector<double> p1 = to_vector(r1.positions());
  ASSERT_EQ(p1.size(), reference.size());
  // Window 1 is measured from window 0's result; totals from the reference.
  EXPECT_LE(relative_difference(apply_step(to_vector(r0.positions()), r1), p1), 1e-12);
  ASSERT_EQ(r1.total_displacement_size(), r1.displacement_size());
  for (int k = 0; k < r1.moved_nodes_size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      const int i = 3 * r1.moved_nodes(k) + c;
      EXPECT_NEAR(r1.total_displacement(3 * k + c), p1[i] - reference[i], 1e-14);
    }
  }
}

TEST_F(RpcTest, TrackStreamsFrames) {
  const std::string id = create_session(*stub_, grid_mesh(20));
  TrackStream track(*stub_);
  for (int k = 0; k < 5; ++k) {
    // Later frames may leave the session out.
    v1::Frame f = frame(k == 0 ? id : "", k, circle(0.45 + 0.02 * k, 0.5));
    f.set_time(0.1 * k);
    v1::StepResult r;
    ASSERT_TRUE(track.step(f, &r));
    EXPECT_EQ(r.status(), v1::StepResult::ALIGNED) << "frame " << k << ": " << r.message();
    EXPECT_EQ(r.window(), k);
    EXPECT_DOUBLE_EQ(r.time(), 0.1 * k);
  }
  EXPECT_TRUE(track.finish().ok());
}

TEST_F(RpcTest, GetMeshBeforeAndAfterSteps) {
  const Mesh mesh = grid_mesh(20);
  const std::string id = create_session(*stub_, mesh);
  v1::GetMeshResponse m = get_mesh(*stub_, id);
  EXPECT_EQ(to_vector(m.reference_xyz()), xyz_of(mesh));
  EXPECT_EQ(to_vector(m.current_xyz()), xyz_of(mesh));
  EXPECT_EQ(to_vector(m.committed_xyz()), xyz_of(mesh));
  EXPECT_EQ(m.triangles_size(), 3 * mesh.num_triangles());
  EXPECT_FALSE(m.has_window());
  EXPECT_FALSE(m.has_pending());

  v1::StepResult r;
  ASSERT_TRUE(aligned(*stub_, id, circle(0.5, 0.5), 3, 0, &r, true));
  m = get_mesh(*stub_, id);
  EXPECT_TRUE(m.has_window());
  EXPECT_EQ(m.window(), 3);
  EXPECT_TRUE(m.has_pending());
  EXPECT_EQ(to_vector(m.current_xyz()), to_vector(r.positions()));
  EXPECT_EQ(to_vector(m.committed_xyz()), xyz_of(mesh));  // window 3 is still open
  EXPECT_EQ(to_vector(m.reference_xyz()), xyz_of(mesh));
}

TEST_F(RpcTest, ResetSessionGoesBackToTheReference) {
  const Mesh mesh = grid_mesh(20);
  const std::string id = create_session(*stub_, mesh);
  v1::StepResult r;
  ASSERT_TRUE(align(*stub_, id, circle(0.5, 0.5), 5, 0, &r).ok());
  ASSERT_TRUE(align(*stub_, id, circle(0.52, 0.5), 6, 0, &r).ok());
  ASSERT_TRUE(reset_session(*stub_, id).ok());
  const v1::GetMeshResponse m = get_mesh(*stub_, id);
  EXPECT_EQ(to_vector(m.current_xyz()), xyz_of(mesh));
  EXPECT_EQ(to_vector(m.committed_xyz()), xyz_of(mesh));
  EXPECT_FALSE(m.has_window());
  // Any window goes again, and it starts from the reference.
  EXPECT_TRUE(aligned(*stub_, id, circle(0.5, 0.5), 0, 0, &r));
}

TEST_F(RpcTest, CloseSessionForgetsIt) {
  const std::string id = create_session(*stub_, grid_mesh(8));
  ASSERT_TRUE(close_session(*stub_, id).ok());
  EXPECT_EQ(get_mesh_status(*stub_, id).error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST_F(RpcTest, HealthIsServing) {
  auto health = grpc::health::v1::Health::NewStub(
      grpc::CreateChannel(server_->address(), grpc::InsecureChannelCredentials()));
  grpc::ClientContext ctx;
  set_deadline(ctx);
  grpc::health::v1::HealthCheckRequest request;
  grpc::health::v1::HealthCheckResponse response;
  ASSERT_TRUE(health->Check(&ctx, request, &response).ok());
  EXPECT_EQ(response.status(), grpc::health::v1::HealthCheckResponse::SERVING);

  EXPECT_EQ(check_health(server_->address(), std::chrono::seconds(10)), Health::Serving);
  EXPECT_EQ(run_process({RALIGN_CLIENT_BINARY, "health", "--server", server_->address()}).exit_code,
            0);
}

TEST_F(RpcTest, ReflectionListsTheService) {
  auto reflection = grpc::reflection::v1alpha::ServerReflection::NewStub(
      grpc::CreateChannel(server_->address(), grpc::InsecureChannelCredentials()));
  grpc::ClientContext ctx;
  set_deadline(ctx);
  auto stream = reflection->ServerReflectionInfo(&ctx);
  grpc::reflection::v1alpha::ServerReflectionRequest request;
  request.set_list_services("");
  ASSERT_TRUE(stream->Write(request));
  grpc::reflection::v1alpha::ServerReflectionResponse response;
  ASSERT_TRUE(stream->Read(&response));
  stream->WritesDone();
  EXPECT_TRUE(stream->Finish().ok());
  std::set<std::string> names;
  for (const auto& s : response.list_services_response().service()) names.insert(s.name());
  EXPECT_TRUE(names.count("ralign.v1.AlignmentService")) << "services: " << names.size();
  EXPECT_TRUE(names.count("grpc.health.v1.Health"));
}

}  // namespace
}  // namespace ralign::test
