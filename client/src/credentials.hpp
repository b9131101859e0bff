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

}  // namespace ralign::client
