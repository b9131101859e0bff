// Who may talk to the server: TLS for the transport, bearer tokens for the
// caller, and which caller owns which session.
//
//   server_credentials  TLS (certificate, key, optionally the CA that client
//                       certificates must chain to) or plaintext
//   Authenticator       "authorization: Bearer <token>" on every
//                       AlignmentService call, checked in constant time;
//                       UNAUTHENTICATED when missing or wrong. Tokens come
//                       from --token-file or $RALIGN_TOKEN and are never logged.
//   SessionOwners       with tokens on, a session is visible only to the
//                       token that created it: another token gets NOT_FOUND,
//                       exactly as for a session that does not exist.
//
// The health and reflection services stay open (probes send no token), and
// so does a plaintext --health-listen port, on which the Authenticator
// refuses AlignmentService calls when TLS is on.
#pragma once

#include <grpcpp/grpcpp.h>

#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "session.hpp"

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

  // Who calls: "" with tokens off, else "token-N", N the token's place in
  // the list (1-based): a name for logs and ownership that does not reveal
  // the token. Every token is compared, in time independent of their
  // content. Throws Unauthenticated for a missing or wrong token, and for a
  // plaintext connection when TLS is required.
  std::string caller(const grpc::ServerContext& context) const;

 private:
  std::vector<std::string> tokens_;
  bool require_tls_ = false;
};

// Which caller created which session. Entries of sessions that are gone
// (closed, or reaped when idle) are dropped at the next claim.
class SessionOwners {
 public:
  void claim(const std::shared_ptr<Session>& session, const std::string& caller);
  // True when `caller` created the session `id`.
  bool owns(const std::string& id, const std::string& caller) const;
  void release(const std::string& id);

 private:
  struct Owner {
    std::string caller;
    std::weak_ptr<Session> session;
  };
  mutable std::mutex mutex_;
  std::unordered_map<std::string, Owner> owners_;
};

}  // namespace ralign::server
