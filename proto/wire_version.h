// The build and wire-protocol identity both sides of proto/bdlc.proto
// compare at Join: a worker of another build could render other pixels.
#pragma once

#include <cstdint>

namespace bdlc {

constexpr uint32_t kWireProtocol = 1;
constexpr const char* kBuildVersion = "0.1.0";

}  // namespace bdlc
