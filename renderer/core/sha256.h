// SHA-256 as lowercase hex: the content digest of scene files, bundles
// and the frame's shared data (OpenSSL's implementation).
#pragma once

#include <string>
#include <string_view>

namespace bdlc {

std::string Sha256Hex(std::string_view bytes);

}  // namespace bdlc
