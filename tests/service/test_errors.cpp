// Bad input of every kind, and the server's limits: each gives the right
// status with a message, and the server goes on.
#include <cmath>
#include <limits>
#include <thread>

#include "ralign/io/mesh_io.hpp"
#include "ralign/quality.hpp"
#include "support.hpp"

namespace ralign::test {
namespace {

using namespace std::chrono_literals;

grpc::Status create(v1::AlignmentService::Stub& stub, const v1::CreateSessionRequest& request,
                    v1::CreateSessionResponse* response = nullptr) {
  grpc::ClientContext ctx;
  set_deadline(ctx);
  v1::CreateSessionResponse ignored;
  return stub.CreateSession(&ctx, request, response ? response : &ignored);
}

v1::CreateSessionRequest file_request(const std::string& content, const std::string& format) {
  v1::CreateSessionRequest r;
  r.mutable_file()->set_content(content);
  r.mutable_file()->set_format(format);
  return r;
}

using ErrorTest = ServiceTest;

TEST_F(ErrorTest, MalformedMeshes) {
  std::vector<std::pair<std::string, v1::CreateSessionRequest>> bad;
  bad.emplace_back("no mesh", v1::CreateSessionRequest{});
  bad.emplace_back("garbage gmsh", file_request("$MeshFormat\nnot a mesh\n", "msh"));
  bad.emplace_back("garbage vtk", file_request(std::string("\x00\x01\xff binary", 11), "vtk"));
  bad.emplace_back("empty obj", file_request("", "obj"));
  bad.emplace_back("truncated off", file_request("OFF\n4 2 0\n0 0 0\n1 0 0\n", "off"));
  bad.emplace_back("unknown format", file_request("OFF\n", "stl"));
  {
    v1::CreateSessionRequest r;
    *r.mutable_mesh() = to_proto(grid_mesh(2));
    r.mutable_mesh()->add_node_xyz(1.0);  // not 3 a node
    bad.emplace_back("xyz not 3 a node", r);
  }
  {
    v1::CreateSessionRequest r;
    *r.mutable_mesh() = to_proto(grid_mesh(2));
    r.mutable_mesh()->set_triangles(4, 1000);  // index out of range
    bad.emplace_back("index out of range", r);
  }
  {
    v1::CreateSessionRequest r;
    *r.mutable_mesh() = to_proto(grid_mesh(2));
    r.mutable_mesh()->set_node_xyz(0, std::numeric_limits<double>::quiet_NaN());
    bad.emplace_back("NaN coordinate", r);
  }
  {
    v1::CreateSessionRequest r;
    r.mutable_mesh()->add_node_xyz(0);
    r.mutable_mesh()->add_node_xyz(0);
    r.mutable_mesh()->add_node_xyz(0);
    bad.emplace_back("no triangles", r);
  }
  {  // NaN qualities, then a histogram index out of bounds, before (issue 13)
    v1::CreateSessionRequest r;
    *r.mutable_mesh() = to_proto(grid_mesh(2));
    for (int k = 2; k < r.mesh().node_xyz_size(); k += 3) r.mutable_mesh()->set_node_xyz(k, 1e300);
    bad.emplace_back("every node at z = 1e300", r);
  }
  {
    v1::CreateSessionRequest r;
    *r.mutable_mesh() = to_proto(grid_mesh(2));
    r.mutable_options()->set_n(9);
    bad.emplace_back("bad option", r);
  }
  for (const auto& [what, request] : bad) {
    const grpc::Status s = create(*stub_, request);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT)
        << what << ": " << s.error_message();
    EXPECT_FALSE(s.error_message().empty()) << what;
  }
  // Still serving.
  EXPECT_FALSE(create_session(*stub_, grid_mesh(4)).empty());
}

// A node in no triangle, off z = 0, as the last node: it took the server
// down (a read past the end of the vertex-to-triangle table) before issue 13.
// Now it stays where it is, and the server goes on.
TEST_F(ErrorTest, NodeInNoTriangleStaysWhereItIs) {
  Mesh mesh = grid_mesh(12);
  mesh.nodes.emplace_back(0.75, 0.5, 2.0);  // over the circle's path
  const int node = mesh.num_nodes() - 1;
  const std::string id = create_session(*stub_, mesh);
  v1::StepResult result;
  ASSERT_TRUE(aligned(*stub_, id, circle(0.5, 0.5), 0, 0, &result, true));
  ASSERT_EQ(result.positions_size(), 3 * mesh.num_nodes());
  EXPECT_EQ(result.positions(3 * node), 0.75);
  EXPECT_EQ(result.positions(3 * node + 1), 0.5);
  EXPECT_EQ(result.positions(3 * node + 2), 2.0);
  for (int v : result.moved_nodes()) EXPECT_NE(v, node);
  EXPECT_FALSE(create_session(*stub_, grid_mesh(4)).empty());  // still serving
}

std::vector<std::pair<std::string, std::vector<CurveSpec>>> bad_curve_sets() {
  std::vector<std::pair<std::string, std::vector<CurveSpec>>> bad;
  auto c = circle(0.5, 0.5);
  c[0].points.resize(1);
  bad.emplace_back("one point", c);
  c = circle(0.5, 0.5);
  c[0].points[3] = Vec2(std::nan(""), 0.5);
  bad.emplace_back("NaN point", c);
  c = circle(0.5, 0.5);
  c[0].corners = {99};
  bad.emplace_back("corner out of range", c);
  c = circle(0.5, 0.5);
  c[0].prescribed = {-1};
  bad.emplace_back("prescribed out of range", c);
  c = circle(0.5, 0.5);
  c[0].points[4] = c[0].points[3];
  bad.emplace_back("repeated point", c);
  c = circle(0.3, 0.5, 0.1);
  auto d = circle(0.7, 0.5, 0.1);
  c.push_back(d[0]);
  bad.emplace_back("duplicate ids", c);
  c = circle(0.5, 0.5);
  c[0].id = "";
  bad.emplace_back("empty id", c);
  return bad;
}

TEST_F(ErrorTest, BadCurvesInAlign) {
  const std::string id = create_session(*stub_, grid_mesh(20));
  for (const auto& [what, curves] : bad_curve_sets()) {
    v1::StepResult r;
    const grpc::Status s = align(*stub_, id, curves, 0, 0, &r);
    EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << what;
    EXPECT_FALSE(s.error_message().empty()) << what;
  }
  // xy with an odd count cannot be built from CurveSpec: write it by hand.
  grpc::ClientContext ctx;
  set_deadline(ctx);
  v1::AlignRequest request;
  request.set_session_id(id);
  *request.mutable_curves() = to_proto(circle(0.5, 0.5));
  request.mutable_curves()->mutable_curves(0)->add_xy(0.5);
  v1::StepResult r;
  EXPECT_EQ(stub_->Align(&ctx, request, &r).error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  // The session is untouched and works.
  EXPECT_FALSE(get_mesh(*stub_, id).has_window());
  EXPECT_TRUE(aligned(*stub_, id, circle(0.5, 0.5), 0, 0, &r));
}

TEST_F(ErrorTest, BadCurvesInTrackAreRejectedFramesAndTheStreamGoesOn) {
  const std::string id = create_session(*stub_, grid_mesh(20));
  TrackStream track(*stub_);
  long window = 0;
  for (const auto& [what, curves] : bad_curve_sets()) {
    v1::StepResult r;
    ASSERT_TRUE(track.step(frame(id, window++, curves), &r)) << what;
    EXPECT_EQ(r.status(), v1::StepResult::REJECTED) << what;
    EXPECT_FALSE(r.message().empty()) << what;
    EXPECT_EQ(r.moved_nodes_size(), 0) << what;
  }
  // A frame naming another session is rejected; one naming none is for the stream's own.
  v1::StepResult r;
  ASSERT_TRUE(track.step(frame("0123456789abcdef0123456789abcdef", window, circle(0.5, 0.5)), &r));
  EXPECT_EQ(r.status(), v1::StepResult::REJECTED);
  ASSERT_TRUE(track.step(frame("", window, circle(0.5, 0.5)), &r));
  EXPECT_EQ(r.status(), v1::StepResult::ALIGNED) << r.message();
  EXPECT_TRUE(track.finish().ok());
}

// A rejected step reports the figures of the mesh it leaves (issue 27,
// finding 8): a Track frame refused by the solver (its curve leaves the mesh)
// those of the session's current mesh, not an empty report; a step the
// solver cannot untangle (a turned-over triangle of three boundary nodes)
// those of the mesh as it was, not those of the tangled mesh it reached.
TEST_F(ErrorTest, ARejectedStepReportsTheMeshItLeaves) {
  const std::string id = create_session(*stub_, grid_mesh(20));
  v1::StepResult first;
  ASSERT_TRUE(aligned(*stub_, id, circle(0.5, 0.5), 0, 0, &first));
  TrackStream track(*stub_);
  v1::StepResult r;
  ASSERT_TRUE(track.step(frame(id, 0, circle(1.2, 0.5)), &r));
  EXPECT_EQ(r.status(), v1::StepResult::REJECTED);
  const v1::QualitySummary& left = first.report().quality_after();
  EXPECT_EQ(r.report().quality_after().count(), 800);
  EXPECT_EQ(r.report().quality_after().min(), left.min());
  EXPECT_EQ(r.report().quality_after().mean(), left.mean());
  EXPECT_EQ(r.report().quality_before().min(), left.min());
  EXPECT_TRUE(track.finish().ok());

  Mesh tangled = grid_mesh(4);
  tangled.nodes[4] = Vec3(0.8, 0.2, 0);  // the corner (1, 0) across its triangle's diagonal
  const QualitySummary given = summarize_quality(tangled);
  const std::string bad = create_session(*stub_, tangled);
  ASSERT_TRUE(align(*stub_, bad, circle(0.45, 0.5, 0.2, 12), 0, 0, &r).ok());
  EXPECT_EQ(r.status(), v1::StepResult::REJECTED) << r.message();
  EXPECT_EQ(r.report().quality_after().count(), 32);
  EXPECT_EQ(r.report().quality_after().inverted(), 1);
  EXPECT_EQ(r.report().quality_after().min(), given.min);
  EXPECT_EQ(r.report().quality_after().mean(), given.mean);
}

TEST_F(ErrorTest, UnknownSession) {
  const std::string nobody = "00000000000000000000000000000000";
  v1::StepResult r;
  EXPECT_EQ(align(*stub_, nobody, circle(0.5, 0.5), 0, 0, &r).error_code(),
            grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(get_mesh_status(*stub_, nobody).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(reset_session(*stub_, nobody).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(close_session(*stub_, nobody).error_code(), grpc::StatusCode::NOT_FOUND);
  for (const std::string& first : {nobody, std::string()}) {
    TrackStream track(*stub_);
    track->Write(frame(first, 0, circle(0.5, 0.5)));
    track->WritesDone();
    v1::StepResult ignored;
    EXPECT_FALSE(track->Read(&ignored));
    EXPECT_EQ(track->Finish().error_code(),
              first.empty() ? grpc::StatusCode::INVALID_ARGUMENT : grpc::StatusCode::NOT_FOUND);
  }
}

TEST_F(ErrorTest, LowerWindowIsRefused) {
  const std::string id = create_session(*stub_, grid_mesh(20));
  v1::StepResult r;
  ASSERT_TRUE(align(*stub_, id, circle(0.5, 0.5), 4, 0, &r).ok());
  const v1::GetMeshResponse before = get_mesh(*stub_, id);
  const grpc::Status s = align(*stub_, id, circle(0.52, 0.5), 3, 0, &r);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_NE(s.error_message().find("window"), std::string::npos) << s.error_message();

  TrackStream track(*stub_);
  ASSERT_TRUE(track.step(frame(id, 2, circle(0.52, 0.5)), &r));
  EXPECT_EQ(r.status(), v1::StepResult::REJECTED);
  EXPECT_EQ(r.session_window(), 4);
  EXPECT_TRUE(track.finish().ok());

  const v1::GetMeshResponse after = get_mesh(*stub_, id);
  EXPECT_EQ(after.SerializeAsString(), before.SerializeAsString());
}

TEST_F(ErrorTest, SecondConcurrentStreamOnASession) {
  const std::string id = create_session(*stub_, grid_mesh(20));
  TrackStream first(*stub_);
  v1::Frame f = frame(id, 0, circle(0.5, 0.5));
  v1::StepResult r;
  ASSERT_TRUE(first.step(f, &r));  // the first stream holds the session now

  {
    TrackStream second(*stub_);
    f.set_window(1);
    second->Write(f);
    second->WritesDone();
    EXPECT_FALSE(second->Read(&r));
    const grpc::Status s = second->Finish();
    EXPECT_EQ(s.error_code(), grpc::StatusCode::FAILED_PRECONDITION) << s.error_message();
  }
  // The first stream is unaffected.
  f.set_window(1);
  ASSERT_TRUE(first.step(f, &r));
  EXPECT_EQ(r.status(), v1::StepResult::ALIGNED);
  EXPECT_TRUE(first.finish().ok());

  // Once it ended, a new stream may attach.
  TrackStream third(*stub_);
  f.set_window(2);
  ASSERT_TRUE(third.step(f, &r));
  EXPECT_EQ(r.status(), v1::StepResult::ALIGNED);
  EXPECT_TRUE(third.finish().ok());
}

class SmallMessageTest : public ServiceTest {
  std::vector<std::string> server_args() const override { return {"--max-message-mb", "1"}; }
};

TEST_F(SmallMessageTest, OversizedMessageIsResourceExhausted) {
  v1::CreateSessionRequest request;
  *request.mutable_mesh() = to_proto(grid_mesh(250));  // ~3 MB
  ASSERT_GT(request.ByteSizeLong(), 1u << 20);
  const grpc::Status s = create(*stub_, request);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << s.error_message();
  EXPECT_FALSE(create_session(*stub_, grid_mesh(20)).empty());  // small ones still go
}

class FewSessionsTest : public ServiceTest {
  std::vector<std::string> server_args() const override {
    return {"--max-sessions", "2", "--max-nodes", "500"};
  }
};

TEST_F(FewSessionsTest, TooManySessions) {
  const std::string a = create_session(*stub_, grid_mesh(4));
  create_session(*stub_, grid_mesh(4));
  v1::CreateSessionRequest request;
  *request.mutable_mesh() = to_proto(grid_mesh(4));
  EXPECT_EQ(create(*stub_, request).error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  ASSERT_TRUE(close_session(*stub_, a).ok());
  EXPECT_TRUE(create(*stub_, request).ok());  // room again
}

TEST_F(FewSessionsTest, TooManyNodes) {
  v1::CreateSessionRequest request;
  *request.mutable_mesh() = to_proto(grid_mesh(30));  // 961 nodes > 500
  const grpc::Status s = create(*stub_, request);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_NE(s.error_message().find("nodes"), std::string::npos) << s.error_message();
  request = file_request(io::format_mesh(grid_mesh(30), io::MeshFormat::Obj), "obj");
  EXPECT_EQ(create(*stub_, request).error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
}

class IdleTimeoutTest : public ServiceTest {
  std::vector<std::string> server_args() const override { return {"--idle-timeout", "1"}; }
};

TEST_F(IdleTimeoutTest, IdleSessionsAreClosed) {
  const std::string idle = create_session(*stub_, grid_mesh(4));
  const std::string busy = create_session(*stub_, grid_mesh(4));
  for (int i = 0; i < 8; ++i) {  // keep one in use for 2 s
    std::this_thread::sleep_for(250ms);
    get_mesh(*stub_, busy);
  }
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(get_mesh_status(*stub_, idle).error_code(), grpc::StatusCode::NOT_FOUND);
  get_mesh(*stub_, busy);  // still there
}

}  // namespace
}  // namespace ralign::test
