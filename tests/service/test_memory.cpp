// Memory admission (--max-memory-mb): sessions are admitted by the bytes
// estimated from their mesh (server/memory_estimate.hpp); the one that would
// pass the limit is refused, saying the numbers, and room comes back when a
// session closes.
#include "memory_estimate.hpp"
#include "support.hpp"

namespace ralign::test {
namespace {

const Mesh& big() {
  static const Mesh m = grid_mesh(150);
  return m;
}

long big_bytes() {
  return server::estimate_session_bytes(big().num_nodes(), big().num_triangles());
}

class MemoryLimitTest : public ServiceTest {
 protected:
  // Room for the server, a message of 4 MiB and one and a half big sessions.
  long limit_mb() const {
    return (server::server_base_bytes() + (4 << 20) + 3 * big_bytes() / 2) >> 20;
  }
  std::vector<std::string> server_args() const override {
    return {"--max-memory-mb", std::to_string(limit_mb()), "--max-message-mb", "4"};
  }

  grpc::Status create(const Mesh& mesh, v1::CreateSessionResponse* response) {
    grpc::ClientContext ctx;
    set_deadline(ctx);
    v1::CreateSessionRequest request;
    *request.mutable_mesh() = to_proto(mesh);
    return stub_->CreateSession(&ctx, request, response);
  }
};

TEST_F(MemoryLimitTest, TheSessionThatWouldPassTheLimitIsRefused) {
  v1::CreateSessionResponse first, second, small;
  ASSERT_TRUE(create(big(), &first).ok());
  EXPECT_EQ(first.memory_estimate_bytes(), big_bytes());
  const grpc::Status refused = create(big(), &second);
  EXPECT_EQ(refused.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  const std::string& m = refused.error_message();
  for (const std::string& says : {std::to_string(big().num_nodes()) + " nodes",
                                  "--max-memory-mb " + std::to_string(limit_mb()),
                                  std::string("1 sessions"), std::string(" MiB")}) {
    EXPECT_NE(m.find(says), std::string::npos) << "'" << says << "' not in: " << m;
  }
  ASSERT_TRUE(create(grid_mesh(10), &small).ok());  // a small one still fits
  ASSERT_TRUE(close_session(*stub_, first.session_id()).ok());
  EXPECT_TRUE(create(big(), &second).ok());  // room again
}

TEST_F(MemoryLimitTest, AnUploadIsRefusedAsSoonAsItIsTooLarge) {
  const Mesh huge = grid_mesh(400);  // 160,801 nodes: far more than the limit
  grpc::ClientContext ctx;
  set_deadline(ctx);
  v1::CreateSessionResponse response;
  auto writer = stub_->CreateSessionStream(&ctx, &response);
  const std::vector<double> xyz = xyz_of(huge);
  constexpr std::size_t kPart = 1 << 16;  // doubles a message
  for (std::size_t at = 0; at < xyz.size(); at += kPart) {
    v1::CreateSessionRequest part;
    part.mutable_mesh()->mutable_node_xyz()->Add(xyz.begin() + at,
                                                 xyz.begin() + std::min(xyz.size(), at + kPart));
    if (!writer->Write(part)) break;
  }
  writer->WritesDone();
  const grpc::Status s = writer->Finish();
  ASSERT_EQ(s.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED) << s.error_message();
  // "a session on N nodes needs ...": N is what had come when it was refused.
  const std::string& m = s.error_message();
  const auto at = m.find("a session on ");
  ASSERT_NE(at, std::string::npos) << m;
  EXPECT_LT(std::stol(m.substr(at + 13)), huge.num_nodes()) << m;
}

}  // namespace
}  // namespace ralign::test
