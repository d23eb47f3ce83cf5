// The token check every server of the wire makes (coordinator and peers):
// metadata "authorization: Bearer <token>", compared in constant time.
#pragma once

#include <string>

#include <grpcpp/server_context.h>

namespace bdlc {

// True when `token` is empty (a loopback server started without one) or
// the call carries exactly it.
bool HasBearerToken(const grpc::ServerContext& ctx, const std::string& token);

}  // namespace bdlc
