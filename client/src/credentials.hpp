// How the client library authenticates: the channel's credentials (TLS or
// plaintext) and the bearer token every call carries.
#pragma once

#include <grpcpp/grpcpp.h>

#include <memory>
#include <string>

#include "ralign/client.hpp"

namespace ralign::client {

// SslCredentials for tls.enabled, InsecureChannelCredentials otherwise.
std::shared_ptr<grpc::ChannelCredentials> channel_credentials(const TlsOptions& tls);

// Adds "authorization: Bearer <token>" to the call; nothing for an empty token.
void add_token(grpc::ClientContext& context, const std::string& token);

// The header naming the session a call is for, on every call of a session:
// a proxy routes by it (docker/README.md, "Scaled out").
inline constexpr const char* kSessionHeader = "x-ralign-session";
// Adds it; nothing for an empty id.
void add_session(grpc::ClientContext& context, const std::string& session_id);
// 128 random bits as 32 hex digits: a session id the client chooses.
std::string new_session_id();

}  // namespace ralign::client
