// TLS and bearer tokens (server/security.hpp), against the real server on
// loopback. The certificates are made at test time with openssl: a CA, a
// server certificate for 127.0.0.1 and localhost, a client certificate, and
// a second CA that signs nothing of ours.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "grpc/health/v1/health.grpc.pb.h"
#include "ralign/client.hpp"
#include "ralign/io/curve_json.hpp"
#include "ralign/io/mesh_io.hpp"
#include "support.hpp"

namespace ralign::test {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const char kTokenA[] = "alpha-7f3c9e1d2b";
const char kTokenB[] = "bravo-0a8d6f4e5c";

// Runs a shell command line quietly; true when it exits 0.
bool sh(const std::string& command) {
  return std::system((command + " >/dev/null 2>&1").c_str()) == 0;
}

// The test certificates, made once for the whole suite.
struct Pki {
  fs::path dir;
  bool ok = false;
  std::string why;  // when !ok

  fs::path operator/(const std::string& name) const { return dir / name; }
  std::string pem(const std::string& name) const {
    return read_credential_file((dir / name).string());
  }
};

Pki make_pki() {
  Pki pki;
  if (!sh("command -v openssl")) {
    pki.why = "openssl is not installed (scripts/install-deps installs it)";
    return pki;
  }
  pki.dir = fs::temp_directory_path() / ("ralign-security-" + std::to_string(getpid()));
  fs::create_directories(pki.dir);
  const std::string d = pki.dir.string();
  const std::string key = "openssl req -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes ";
  const auto ca = [&](const std::string& name) {
    return sh("cd " + d + " && " + key + "-x509 -days 2 -keyout " + name + ".key -out " + name +
              ".pem -subj '/CN=ralign test " + name +
              "' -addext basicConstraints=critical,CA:TRUE -addext keyUsage=critical,keyCertSign");
  };
  const auto leaf = [&](const std::string& name, const std::string& ext) {
    std::ofstream(pki.dir / (name + ".ext")) << ext << "\n";
    return sh("cd " + d + " && " + key + "-keyout " + name + ".key -out " + name +
              ".csr -subj '/CN=ralign test " + name + "' && openssl x509 -req -in " + name +
              ".csr -CA ca.pem -CAkey ca.key -CAcreateserial -days 2 -out " + name +
              ".pem -extfile " + name + ".ext");
  };
  pki.ok =
      ca("ca") && ca("other-ca") &&
      leaf("server", "subjectAltName=IP:127.0.0.1,DNS:localhost\nextendedKeyUsage=serverAuth") &&
      leaf("client", "extendedKeyUsage=clientAuth");
  std::ofstream(pki.dir / "tokens") << "# two callers\n" << kTokenA << "\n\n" << kTokenB << "\n";
  std::ofstream(pki.dir / "token-b") << kTokenB << "\n";
  if (!pki.ok) pki.why = "openssl could not make the test certificates in " + d;
  return pki;
}

// Removes the certificates when the test program ends.
struct RemoveAtExit {
  fs::path dir;
  ~RemoveAtExit() {
    std::error_code ignored;
    if (!dir.empty()) fs::remove_all(dir, ignored);
  }
};

const Pki& pki() {
  static const Pki p = make_pki();
  static const RemoveAtExit cleanup{p.dir};
  return p;
}

// A caller: a channel (plaintext or TLS) and the token it sends.
struct Caller {
  std::unique_ptr<v1::AlignmentService::Stub> stub;
  std::string token;

  void prepare(grpc::ClientContext& ctx, std::chrono::seconds deadline = 30s) const {
    set_deadline(ctx, deadline);
    if (!token.empty()) ctx.AddMetadata("authorization", "Bearer " + token);
  }

  grpc::Status create(std::string* id) const {
    grpc::ClientContext ctx;
    prepare(ctx, 10s);  // a refused handshake fails fast or at this deadline
    v1::CreateSessionRequest request;
    *request.mutable_mesh() = to_proto(grid_mesh(10));
    v1::CreateSessionResponse response;
    const grpc::Status s = stub->CreateSession(&ctx, request, &response);
    *id = response.session_id();
    return s;
  }

  grpc::Status align(const std::string& id, v1::StepResult* result) const {
    grpc::ClientContext ctx;
    prepare(ctx);
    v1::AlignRequest request;
    request.set_session_id(id);
    *request.mutable_curves() = to_proto(circle(0.5, 0.5));
    return stub->Align(&ctx, request, result);
  }

  grpc::Status get_mesh(const std::string& id) const {
    grpc::ClientContext ctx;
    prepare(ctx);
    v1::GetMeshRequest request;
    request.set_session_id(id);
    v1::GetMeshResponse response;
    return stub->GetMesh(&ctx, request, &response);
  }

  grpc::Status reset(const std::string& id) const {
    grpc::ClientContext ctx;
    prepare(ctx);
    v1::ResetSessionRequest request;
    request.set_session_id(id);
    v1::ResetSessionResponse response;
    return stub->ResetSession(&ctx, request, &response);
  }

  grpc::Status close(const std::string& id) const {
    grpc::ClientContext ctx;
    prepare(ctx);
    v1::CloseSessionRequest request;
    request.set_session_id(id);
    v1::CloseSessionResponse response;
    return stub->CloseSession(&ctx, request, &response);
  }

  // A Track stream of one frame; its final status.
  grpc::Status track(const std::string& id) const {
    grpc::ClientContext ctx;
    prepare(ctx);
    auto stream = stub->Track(&ctx);
    v1::Frame frame;
    frame.set_session_id(id);
    *frame.mutable_curves() = to_proto(circle(0.5, 0.5));
    stream->Write(frame);
    stream->WritesDone();
    v1::StepResult result;
    while (stream->Read(&result)) {
    }
    return stream->Finish();
  }
};

std::shared_ptr<grpc::ChannelCredentials> tls_credentials(const std::string& ca,
                                                          bool client_cert = false) {
  grpc::SslCredentialsOptions o;
  o.pem_root_certs = pki().pem(ca);
  if (client_cert) {
    o.pem_cert_chain = pki().pem("client.pem");
    o.pem_private_key = pki().pem("client.key");
  }
  return grpc::SslCredentials(o);
}

Caller caller(const std::string& address, std::shared_ptr<grpc::ChannelCredentials> creds,
              const std::string& token = "") {
  grpc::ChannelArguments args;
  args.SetInt(GRPC_ARG_USE_LOCAL_SUBCHANNEL_POOL, 1);  // no connection shared between callers
  return {v1::AlignmentService::NewStub(grpc::CreateCustomChannel(address, creds, args)), token};
}

Caller plaintext(const std::string& address, const std::string& token = "") {
  return caller(address, grpc::InsecureChannelCredentials(), token);
}

// A port of 127.0.0.1 free a moment ago (0 when none could be had).
int free_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return 0;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  int port = 0;
  if (bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0) {
    port = ntohs(a.sin_port);
  }
  ::close(fd);
  return port;
}

grpc::health::v1::HealthCheckResponse::ServingStatus health(
    const std::string& address, std::shared_ptr<grpc::ChannelCredentials> creds) {
  auto stub = grpc::health::v1::Health::NewStub(grpc::CreateChannel(address, creds));
  grpc::ClientContext ctx;
  set_deadline(ctx, 10s);
  grpc::health::v1::HealthCheckRequest request;
  grpc::health::v1::HealthCheckResponse response;
  const grpc::Status s = stub->Check(&ctx, request, &response);
  return s.ok() ? response.status() : grpc::health::v1::HealthCheckResponse::UNKNOWN;
}

class SecurityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!pki().ok) GTEST_SKIP() << pki().why;
  }
  void TearDown() override {
    if (server_ && server_->running()) {
      EXPECT_EQ(server_->terminate(), 0);
    }
  }
  void start(std::vector<std::string> args) {
    server_ = std::make_unique<ServerProcess>(std::move(args));
  }
  std::vector<std::string> tls_args() const {
    return {"--tls-cert", (pki() / "server.pem").string(), "--tls-key",
            (pki() / "server.key").string()};
  }
  std::string address() const { return server_->address(); }

  std::unique_ptr<ServerProcess> server_;
};

TEST_F(SecurityTest, PlaintextClientRefusedByTlsServer) {
  start(tls_args());
  std::string id;
  const grpc::Status s = plaintext(address()).create(&id);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAVAILABLE) << s.error_message();
  EXPECT_TRUE(id.empty());
}

TEST_F(SecurityTest, TlsClientAccepted) {
  start(tls_args());
  const Caller c = caller(address(), tls_credentials("ca.pem"));
  std::string id;
  ASSERT_TRUE(c.create(&id).ok());
  v1::StepResult result;
  ASSERT_TRUE(c.align(id, &result).ok());
  EXPECT_EQ(result.status(), v1::StepResult::ALIGNED);
  EXPECT_EQ(health(address(), tls_credentials("ca.pem")),
            grpc::health::v1::HealthCheckResponse::SERVING);
}

TEST_F(SecurityTest, TlsClientTrustingAnotherCaRefused) {
  start(tls_args());
  std::string id;
  const grpc::Status s = caller(address(), tls_credentials("other-ca.pem")).create(&id);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAVAILABLE) << s.error_message();
}

TEST_F(SecurityTest, ClientCertificateRequiredWithClientCa) {
  std::vector<std::string> args = tls_args();
  args.insert(args.end(), {"--tls-client-ca", (pki() / "ca.pem").string()});
  start(args);
  std::string id;
  EXPECT_FALSE(caller(address(), tls_credentials("ca.pem")).create(&id).ok());
  const grpc::Status s = caller(address(), tls_credentials("ca.pem", true)).create(&id);
  EXPECT_TRUE(s.ok()) << s.error_message();
}

TEST_F(SecurityTest, MissingOrWrongTokenUnauthenticated) {
  start({"--token-file", (pki() / "tokens").string()});
  std::string id;
  EXPECT_EQ(plaintext(address()).create(&id).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(plaintext(address(), "alpha").create(&id).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(plaintext(address(), std::string(kTokenA) + "x").create(&id).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  ASSERT_TRUE(plaintext(address(), kTokenA).create(&id).ok());
  // Every RPC checks it, not only CreateSession.
  v1::StepResult result;
  EXPECT_EQ(plaintext(address(), "nope").align(id, &result).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(plaintext(address()).track(id).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_EQ(plaintext(address()).close(id).error_code(), grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_TRUE(plaintext(address(), kTokenA).align(id, &result).ok());
}

TEST_F(SecurityTest, SessionOfOneTokenInvisibleToAnother) {
  start({"--token-file", (pki() / "tokens").string()});
  const Caller a = plaintext(address(), kTokenA);
  const Caller b = plaintext(address(), kTokenB);
  std::string id;
  ASSERT_TRUE(a.create(&id).ok());
  v1::StepResult result;
  // NOT_FOUND, the same answer as for a session that does not exist.
  EXPECT_EQ(b.align(id, &result).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(b.get_mesh(id).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(b.reset(id).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(b.track(id).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_EQ(b.close(id).error_code(), grpc::StatusCode::NOT_FOUND);
  grpc::Status missing = b.get_mesh(std::string(32, '0'));
  grpc::Status foreign = b.get_mesh(id);
  EXPECT_EQ(foreign.error_code(), missing.error_code());
  // The owner still has it, untouched by the other's attempts.
  EXPECT_TRUE(a.align(id, &result).ok());
  EXPECT_EQ(result.status(), v1::StepResult::ALIGNED);
  EXPECT_TRUE(a.track(id).ok());
  EXPECT_TRUE(a.close(id).ok());
  // B's own sessions work.
  std::string mine;
  ASSERT_TRUE(b.create(&mine).ok());
  EXPECT_TRUE(b.get_mesh(mine).ok());
  EXPECT_EQ(a.get_mesh(mine).error_code(), grpc::StatusCode::NOT_FOUND);
}

TEST_F(SecurityTest, OwnersSurviveARestartAndNoTokenIsStored) {
  TempDir state;
  const std::vector<std::string> args = {"--token-file", (pki() / "tokens").string(), "--state-dir",
                                         state.path()};
  start(args);
  std::string id;
  ASSERT_TRUE(plaintext(address(), kTokenA).create(&id).ok());
  server_->kill_hard();
  start(args);
  EXPECT_EQ(plaintext(address(), kTokenB).get_mesh(id).error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_TRUE(plaintext(address(), kTokenA).get_mesh(id).ok());
  // The database keeps a hash of the owner's token, never the token.
  EXPECT_EQ(server_->terminate(), 0);
  bool found_session = false;
  for (const auto& file : fs::directory_iterator(state.path())) {
    std::ifstream in(file.path(), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(bytes.find(kTokenA), std::string::npos) << file.path();
    found_session = found_session || bytes.find(id) != std::string::npos;
  }
  EXPECT_TRUE(found_session) << "the session is not in " << state.path();
}

TEST_F(SecurityTest, TokenFromEnvironment) {
  setenv("RALIGN_TOKEN", kTokenB, 1);
  start({});
  unsetenv("RALIGN_TOKEN");
  std::string id;
  EXPECT_EQ(plaintext(address(), kTokenA).create(&id).error_code(),
            grpc::StatusCode::UNAUTHENTICATED);
  EXPECT_TRUE(plaintext(address(), kTokenB).create(&id).ok());
}

TEST_F(SecurityTest, HealthNeedsNoToken) {
  start({"--token-file", (pki() / "tokens").string()});
  EXPECT_EQ(health(address(), grpc::InsecureChannelCredentials()),
            grpc::health::v1::HealthCheckResponse::SERVING);
}

// A TLS server's plaintext --health-listen port answers probes, not the service.
TEST_F(SecurityTest, PlaintextHealthPortServesHealthOnly) {
  const int port = free_port();
  ASSERT_GT(port, 0);
  const std::string health_address = "127.0.0.1:" + std::to_string(port);
  std::vector<std::string> args = tls_args();
  args.insert(args.end(), {"--health-listen", health_address});
  start(args);
  EXPECT_EQ(health(health_address, grpc::InsecureChannelCredentials()),
            grpc::health::v1::HealthCheckResponse::SERVING);
  std::string id;
  const grpc::Status s = plaintext(health_address).create(&id);
  EXPECT_EQ(s.error_code(), grpc::StatusCode::UNAUTHENTICATED) << s.error_message();
  EXPECT_TRUE(caller(address(), tls_credentials("ca.pem")).create(&id).ok());
}

// The client library and ralign-client, with TLS, a client certificate and a token.
TEST_F(SecurityTest, ClientLibraryAndCliOverTlsWithToken) {
  std::vector<std::string> args = tls_args();
  args.insert(args.end(), {"--tls-client-ca", (pki() / "ca.pem").string(), "--token-file",
                           (pki() / "tokens").string()});
  start(args);
  ClientOptions options;
  options.server = address();
  options.tls = tls_from_files((pki() / "ca.pem").string(), (pki() / "client.pem").string(),
                               (pki() / "client.key").string());
  options.token = bearer_token((pki() / "token-b").string());
  EXPECT_EQ(options.token, kTokenB);
  options.deadline = 30s;
  {
    Client client(options);
    client.open(grid_mesh(10));
    EXPECT_TRUE(client.advance(circle(0.5, 0.5)).aligned());
    EXPECT_TRUE(client.advance(circle(0.52, 0.5)).aligned());
  }
  EXPECT_EQ(check_health(options), Health::Serving);

  const std::vector<std::string> tls = {"--tls-ca",   (pki() / "ca.pem").string(),
                                        "--tls-cert", (pki() / "client.pem").string(),
                                        "--tls-key",  (pki() / "client.key").string()};
  std::vector<std::string> cli = {RALIGN_CLIENT_BINARY, "health", "--server", address()};
  cli.insert(cli.end(), tls.begin(), tls.end());
  const ProcessResult serving = run_process(cli);
  EXPECT_EQ(serving.exit_code, 0) << serving.out;
  EXPECT_EQ(serving.out, "SERVING\n");

  // track: a token is needed for the service, not for health.
  const fs::path dir = pki() / "cli";
  fs::create_directories(dir);
  io::write_mesh((dir / "grid.vtk").string(), grid_mesh(10));
  {
    std::ofstream frames(dir / "frames.jsonl");
    for (int k = 0; k < 2; ++k) {
      CurveDocument doc;
      doc.step = k;
      doc.curves = circle(0.5 + 0.02 * k, 0.5);
      frames << io::to_json(doc) << "\n";
    }
  }
  std::vector<std::string> track = {RALIGN_CLIENT_BINARY,
                                    "track",
                                    "--server",
                                    address(),
                                    "--mesh",
                                    (dir / "grid.vtk").string(),
                                    "--frames",
                                    (dir / "frames.jsonl").string(),
                                    "--out-dir",
                                    (dir / "out").string(),
                                    "--deadline-ms",
                                    "20000"};
  track.insert(track.end(), tls.begin(), tls.end());
  EXPECT_EQ(run_process(track).exit_code, 1) << "no token: the server refuses the session";
  track.insert(track.end(), {"--token-file", (pki() / "token-b").string()});
  const ProcessResult tracked = run_process(track);
  EXPECT_EQ(tracked.exit_code, 0) << tracked.out;
  EXPECT_TRUE(fs::exists(dir / "out" / "step_0001.vtu"));
}

}  // namespace
}  // namespace ralign::test
