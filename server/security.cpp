#include "security.hpp"

#include <openssl/evp.h>
#include <spdlog/spdlog.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string_view>

namespace ralign::server {

namespace {

std::string read_file(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  if (!in || in.bad()) throw std::runtime_error("cannot read " + std::string(what) + " " + path);
  return text.str();
}

std::string trimmed(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(first, last - first + 1));
}

// Equal contents, in time that depends on the lengths only.
bool equal_constant_time(std::string_view a, std::string_view b) {
  const std::size_t n = std::max(a.size(), b.size());
  unsigned diff = a.size() == b.size() ? 0u : 1u;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff |= static_cast<unsigned>(x ^ y);
  }
  return diff == 0;
}

// The token of "authorization: Bearer <token>", or "" when there is none.
std::string bearer_token(const grpc::ServerContext& context) {
  const auto& metadata = context.client_metadata();
  const auto it = metadata.find("authorization");
  if (it == metadata.end()) return {};
  const std::string_view value(it->second.data(), it->second.size());
  constexpr std::string_view scheme = "bearer ";
  if (value.size() <= scheme.size()) return {};
  for (std::size_t i = 0; i < scheme.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(value[i])) != scheme[i]) return {};
  }
  return trimmed(value.substr(scheme.size()));
}

bool over_tls(const grpc::ServerContext& context) {
  const auto auth = context.auth_context();
  if (!auth) return false;
  const auto type = auth->FindPropertyValues(GRPC_TRANSPORT_SECURITY_TYPE_PROPERTY_NAME);
  return !type.empty() && type.front() == GRPC_SSL_TRANSPORT_SECURITY_TYPE;
}

}  // namespace

std::shared_ptr<grpc::ServerCredentials> server_credentials(const TlsFiles& tls) {
  if (tls.cert.empty() && tls.key.empty()) {
    if (!tls.client_ca.empty()) {
      throw std::runtime_error("--tls-client-ca needs --tls-cert and --tls-key");
    }
    return grpc::InsecureServerCredentials();
  }
  if (tls.cert.empty() || tls.key.empty()) {
    throw std::runtime_error("TLS needs both --tls-cert and --tls-key");
  }
  grpc::SslServerCredentialsOptions options(
      tls.client_ca.empty() ? GRPC_SSL_DONT_REQUEST_CLIENT_CERTIFICATE
                            : GRPC_SSL_REQUEST_AND_REQUIRE_CLIENT_CERTIFICATE_AND_VERIFY);
  options.pem_key_cert_pairs.push_back(
      {read_file(tls.key, "TLS key"), read_file(tls.cert, "TLS certificate")});
  if (!tls.client_ca.empty()) options.pem_root_certs = read_file(tls.client_ca, "client CA");
  return grpc::SslServerCredentials(options);
}

std::string owner_hash(const std::string& token) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  if (EVP_Digest(token.data(), token.size(), digest, &size, EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("SHA-256 failed");
  }
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < size; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 15];
  }
  return out;
}

Authenticator::Authenticator(std::vector<std::string> tokens, bool require_tls)
    : tokens_(std::move(tokens)), require_tls_(require_tls) {
  for (const std::string& t : tokens_) owners_.push_back(owner_hash(t));
}

Authenticator Authenticator::from_config(const std::string& token_file, bool require_tls) {
  std::vector<std::string> tokens;
  if (!token_file.empty()) {
    std::istringstream lines(read_file(token_file, "token file"));
    for (std::string line; std::getline(lines, line);) {
      std::string token = trimmed(line);
      if (!token.empty() && token.front() != '#') tokens.push_back(std::move(token));
    }
    if (tokens.empty()) throw std::runtime_error("token file " + token_file + " holds no token");
  } else if (const char* env = std::getenv("RALIGN_TOKEN")) {
    std::string token = trimmed(env);
    if (!token.empty()) tokens.push_back(std::move(token));
  }
  return Authenticator(std::move(tokens), require_tls);
}

Caller Authenticator::caller(const grpc::ServerContext& context) const {
  if (require_tls_ && !over_tls(context)) {
    throw Unauthenticated("this port serves health checks only: use the TLS port");
  }
  if (tokens_.empty()) return {};
  const std::string presented = bearer_token(context);
  std::size_t match = 0;  // 1-based place of the matching token
  for (std::size_t i = 0; i < tokens_.size(); ++i) {
    const bool equal = equal_constant_time(presented, tokens_[i]);
    match |= (equal && match == 0) ? i + 1 : 0;
  }
  if (presented.empty() || match == 0) {
    spdlog::debug("refused a call from {}: {} bearer token", context.peer(),
                  presented.empty() ? "no" : "a wrong");
    throw Unauthenticated(presented.empty() ? "missing bearer token" : "invalid bearer token");
  }
  return {"token-" + std::to_string(match), owners_[match - 1]};
}

}  // namespace ralign::server
