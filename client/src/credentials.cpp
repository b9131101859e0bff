#include "credentials.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

namespace ralign {

namespace {

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

}  // namespace

std::string read_credential_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in || in.bad()) throw ClientError(grpc::StatusCode::INVALID_ARGUMENT, "cannot read " + path);
  return text.str();
}

TlsOptions tls_from_files(const std::string& ca, const std::string& cert, const std::string& key) {
  if (cert.empty() != key.empty()) {
    throw ClientError(grpc::StatusCode::INVALID_ARGUMENT,
                      "a client certificate needs both --tls-cert and --tls-key");
  }
  TlsOptions tls;
  tls.enabled = true;
  if (!ca.empty()) tls.ca_pem = read_credential_file(ca);
  if (!cert.empty()) {
    tls.cert_pem = read_credential_file(cert);
    tls.key_pem = read_credential_file(key);
  }
  return tls;
}

std::string bearer_token(const std::string& token_file) {
  if (token_file.empty()) {
    const char* env = std::getenv("RALIGN_TOKEN");
    return env ? trimmed(env) : std::string();
  }
  std::istringstream lines(read_credential_file(token_file));
  for (std::string line; std::getline(lines, line);) {
    std::string token = trimmed(line);
    if (!token.empty() && token.front() != '#') return token;
  }
  throw ClientError(grpc::StatusCode::INVALID_ARGUMENT, token_file + " holds no token");
}

namespace client {

std::shared_ptr<grpc::ChannelCredentials> channel_credentials(const TlsOptions& tls) {
  if (!tls.enabled) return grpc::InsecureChannelCredentials();
  grpc::SslCredentialsOptions options;
  options.pem_root_certs = tls.ca_pem;
  options.pem_cert_chain = tls.cert_pem;
  options.pem_private_key = tls.key_pem;
  return grpc::SslCredentials(options);
}

void add_token(grpc::ClientContext& context, const std::string& token) {
  if (!token.empty()) context.AddMetadata("authorization", "Bearer " + token);
}

void add_session(grpc::ClientContext& context, const std::string& session_id) {
  if (!session_id.empty()) context.AddMetadata(kSessionHeader, session_id);
}

std::string new_session_id() {
  std::random_device rd;
  std::string id;
  for (int i = 0; i < 4; ++i) {
    char hex[9];
    std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(rd()));
    id += hex;
  }
  return id;
}

}  // namespace client
}  // namespace ralign
