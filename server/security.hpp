// Who may talk to the server: TLS for the transport, bearer tokens for the
// caller, and which caller owns which session.
//
//   server_credentials  TLS (certificate, key, optionally the CA that client
//                       certificates must chain to) or plaintext
//   Authenticator       "authorization: Bearer <token>" on every
//                       AlignmentService call, checked in constant time;
//                       UNAUTHENTICATED when missing or wrong. Tokens come
//                       from --token-file or $RALIGN_TOKEN and are never logged.
//   Caller::owner       with tokens on, a session is visible only to the
//                       token that created it (Session::owner, a SHA-256 of
//                       the token, which is what the session database keeps):
//                       another token gets NOT_FOUND, exactly as for a session
//                       that does not exist.
//
// The health and reflection services stay open (probes send no token), and
// so does a plaintext --health-listen port, on which the Authenticator
// refuses AlignmentService calls when TLS is on.
#pragma once

#include <grpcpp/grpcpp.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ralign::server {

struct TlsFiles {
  std::string cert;       // PEM certificate chain; empty = plaintext
  std::string key;        // PEM private key of the certificate
  std::string client_ca;  // PEM CA bundle: when set, clients must present a certificate it signed
  bool enabled() const { return !cert.empty(); }
};

// Reads the files. Throws std::runtime_error naming the file that cannot be
// read, or saying which of --tls-cert / --tls-key is missing.
std::shared_ptr<grpc::ServerCredentials> server_credentials(const TlsFiles& tls);

// The call carried no valid credentials (UNAUTHENTICATED).
struct Unauthenticated : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Who calls.
struct Caller {
  std::string name;   // for logs: "token-N", N the token's line (1-based); "" with tokens off
  std::string owner;  // owner_hash of the token; "" with tokens off
};

// What a session stores as its owner: SHA-256 of the token, in hex. The
// token cannot be read back from it (as long as tokens are long and random).
std::string owner_hash(const std::string& token);

class Authenticator {
 public:
  Authenticator() = default;  // tokens off, plaintext allowed: every caller is ""
  Authenticator(std::vector<std::string> tokens, bool require_tls);

  // The tokens of `token_file` (one a line; blank lines and lines starting
  // with '#' skipped) or, when it is empty, of $RALIGN_TOKEN (one token);
  // none of either: tokens off. Throws std::runtime_error naming the file
  // when it cannot be read or holds no token.
  static Authenticator from_config(const std::string& token_file, bool require_tls);

  bool tokens_on() const { return !tokens_.empty(); }
  std::size_t token_count() const { return tokens_.size(); }

  // Who calls: Caller{} with tokens off. Every token is compared, in time
  // independent of their content. Throws Unauthenticated for a missing or
  // wrong token, and for a plaintext connection when TLS is required.
  Caller caller(const grpc::ServerContext& context) const;

 private:
  std::vector<std::string> tokens_;
  std::vector<std::string> owners_;  // owner_hash of each token
  bool require_tls_ = false;
};

}  // namespace ralign::server
