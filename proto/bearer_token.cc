#include "proto/bearer_token.h"

#include <algorithm>

namespace bdlc {
namespace {

// Equal without an early exit: the time taken tells nothing of the token.
bool ConstantTimeEqual(const std::string& a, const std::string& b) {
  unsigned char diff = a.size() != b.size();
  for (size_t i = 0; i < std::max(a.size(), b.size()); ++i)
    diff |= (i < a.size() ? a[i] : 0) ^ (i < b.size() ? b[i] : 0);
  return diff == 0;
}

}  // namespace

bool HasBearerToken(const grpc::ServerContext& ctx, const std::string& token) {
  if (token.empty()) return true;
  auto it = ctx.client_metadata().find("authorization");
  if (it == ctx.client_metadata().end()) return false;
  return ConstantTimeEqual(std::string(it->second.data(), it->second.size()), "Bearer " + token);
}

}  // namespace bdlc
