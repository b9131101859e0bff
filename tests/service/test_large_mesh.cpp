// A mesh larger than one message: two million nodes up (CreateSessionStream)
// and down (GetMeshStream) with gRPC's default 4 MiB message limit on both
// ends, and GetMesh asking for some of the arrays only.
#include "ralign/client.hpp"
#include "ralign/io/mesh_io.hpp"
#include "support.hpp"

namespace ralign::test {
namespace {

class LargeMeshTest : public ServiceTest {
  // The state directory is left out: writing 100 MB of mesh would only
  // make the test slower, and persistence is tested elsewhere.
  std::vector<std::string> server_args() const override {
    return {"--max-message-mb", "4", "--state-dir", ""};
  }
  // Freeing a session of two million nodes under AddressSanitizer on a
  // busy machine can take longer than the usual 20 s to stop.
  void TearDown() override {
    if (server_ && server_->running()) {
      EXPECT_EQ(server_->terminate(std::chrono::seconds(120)), 0);
    }
  }
};

TEST_F(LargeMeshTest, TwoMillionNodesGoUpAndComeBackInParts) {
  const Mesh mesh = grid_mesh(1414);  // 2,002,225 nodes, 3,998,792 triangles
  ASSERT_GT(mesh.num_nodes(), 2'000'000);
  ClientOptions o;
  o.server = server_->address();
  o.max_message_mb = 4;  // gRPC's default
  // A test of sizes and parts, not of speed: under ThreadSanitizer opening
  // the session takes 100-125 s (mesh checks, topology, locator), about the
  // client's default deadline of 120 s.
  o.deadline = std::chrono::minutes(10);
  Client client(o);
  const SessionInfo info = client.open(mesh);
  EXPECT_EQ(info.nodes, mesh.num_nodes());
  EXPECT_EQ(info.triangles, mesh.num_triangles());

  const SessionMesh got = client.current_mesh();
  const std::vector<double> xyz = xyz_of(mesh);
  EXPECT_TRUE(got.reference == xyz);
  EXPECT_TRUE(got.committed == xyz);
  EXPECT_TRUE(got.current == xyz);
  std::vector<int> triangles;
  triangles.reserve(3 * mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) triangles.insert(triangles.end(), t.begin(), t.end());
  EXPECT_TRUE(got.triangles == triangles);

  // A unary GetMesh of all of it is more than a message ...
  auto stub = make_stub(server_->address(), 4);
  EXPECT_EQ(get_mesh_status(*stub, client.session_id()).error_code(),
            grpc::StatusCode::RESOURCE_EXHAUSTED);
  // ... but the window state alone, or one array of a smaller mesh, is not.
  grpc::ClientContext ctx;
  set_deadline(ctx);
  v1::GetMeshRequest request;
  request.set_session_id(client.session_id());
  request.set_select_arrays(true);
  v1::GetMeshResponse state;
  ASSERT_TRUE(stub->GetMesh(&ctx, request, &state).ok());
  EXPECT_EQ(state.num_nodes(), mesh.num_nodes());
  EXPECT_EQ(state.num_triangles(), mesh.num_triangles());
  EXPECT_EQ(state.current_xyz_size() + state.committed_xyz_size() + state.reference_xyz_size() +
                state.triangles_size(),
            0);
  EXPECT_EQ(state.commit(), 0);
}

using UploadTest = ServiceTest;

TEST_F(UploadTest, AFileInPartsAndBadUploads) {
  const Mesh mesh = grid_mesh(30);
  const std::string obj = io::format_mesh(mesh, io::MeshFormat::Obj);
  const auto upload = [&](const std::vector<v1::CreateSessionRequest>& parts,
                          v1::CreateSessionResponse* response) {
    grpc::ClientContext ctx;
    set_deadline(ctx);
    auto writer = stub_->CreateSessionStream(&ctx, response);
    for (const auto& p : parts) writer->Write(p);
    writer->WritesDone();
    return writer->Finish();
  };
  // The file cut anywhere, in 7 parts; format and name in the first.
  std::vector<v1::CreateSessionRequest> parts(7);
  const std::size_t size = obj.size() / parts.size() + 1;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    parts[k].mutable_file()->set_content(obj.substr(k * size, size));
  }
  parts[0].mutable_file()->set_format("obj");
  parts[0].mutable_options()->set_epsilon(0.25);
  v1::CreateSessionResponse response;
  const grpc::Status s = upload(parts, &response);
  ASSERT_TRUE(s.ok()) << s.error_message();
  EXPECT_EQ(response.summary().nodes(), mesh.num_nodes());
  EXPECT_EQ(to_vector(get_mesh(*stub_, response.session_id()).reference_xyz()), xyz_of(mesh));

  // Nothing, a first part of neither kind, kinds mixed, options late: refused.
  v1::CreateSessionRequest arrays;
  *arrays.mutable_mesh() = to_proto(grid_mesh(2));
  v1::CreateSessionRequest options_only;
  options_only.mutable_options()->set_n(2);
  const std::vector<std::vector<v1::CreateSessionRequest>> bad = {
      {}, {options_only}, {parts[0], arrays}, {arrays, options_only}};
  for (const auto& b : bad) {
    EXPECT_EQ(upload(b, &response).error_code(), grpc::StatusCode::INVALID_ARGUMENT) << b.size();
  }
}

using FieldSelectionTest = ServiceTest;

TEST_F(FieldSelectionTest, GetMeshReturnsTheArraysAskedFor) {
  const Mesh mesh = grid_mesh(12);
  const std::string id = create_session(*stub_, mesh);
  v1::StepResult r;
  ASSERT_TRUE(aligned(*stub_, id, circle(0.5, 0.5), 0, 0, &r, true));
  const v1::GetMeshResponse all = get_mesh(*stub_, id);
  for (const v1::MeshArray a : {v1::CURRENT, v1::COMMITTED, v1::REFERENCE, v1::TRIANGLES}) {
    grpc::ClientContext ctx;
    set_deadline(ctx);
    v1::GetMeshRequest request;
    request.set_session_id(id);
    request.set_select_arrays(true);
    request.add_arrays(a);
    v1::GetMeshResponse one;
    ASSERT_TRUE(stub_->GetMesh(&ctx, request, &one).ok());
    EXPECT_EQ(one.current_xyz_size(), a == v1::CURRENT ? all.current_xyz_size() : 0);
    EXPECT_EQ(one.committed_xyz_size(), a == v1::COMMITTED ? all.committed_xyz_size() : 0);
    EXPECT_EQ(one.reference_xyz_size(), a == v1::REFERENCE ? all.reference_xyz_size() : 0);
    EXPECT_EQ(one.triangles_size(), a == v1::TRIANGLES ? all.triangles_size() : 0);
    EXPECT_EQ(one.has_pending(), all.has_pending());
    EXPECT_EQ(one.window(), all.window());
  }
  // The stream, merged, is the unary answer.
  grpc::ClientContext ctx;
  set_deadline(ctx);
  v1::GetMeshRequest request;
  request.set_session_id(id);
  auto reader = stub_->GetMeshStream(&ctx, request);
  v1::GetMeshResponse merged, part;
  int parts = 0;
  while (reader->Read(&part)) {
    merged.MergeFrom(part);
    ++parts;
  }
  ASSERT_TRUE(reader->Finish().ok());
  EXPECT_EQ(merged.SerializeAsString(), all.SerializeAsString());
  EXPECT_EQ(parts, 5);  // the window state, then one part an array
  // An unknown array is bad input.
  grpc::ClientContext bad_ctx;
  set_deadline(bad_ctx);
  request.set_select_arrays(true);
  request.add_arrays(static_cast<v1::MeshArray>(42));
  v1::GetMeshResponse ignored;
  EXPECT_EQ(stub_->GetMesh(&bad_ctx, request, &ignored).error_code(),
            grpc::StatusCode::INVALID_ARGUMENT);
}

}  // namespace
}  // namespace ralign::test
