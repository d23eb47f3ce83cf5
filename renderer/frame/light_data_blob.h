// The frame's light data — VPLs and light tree — as one versioned byte
// string with a checksum, for broadcasting to workers and caching by digest.
// Field by field, little-endian: the same data always gives the same bytes
// (no struct padding), whatever the compiler.
#pragma once

#include <string>
#include <string_view>

#include "renderer/lightcuts/light_tree.h"
#include "renderer/vpl/vpl.h"

namespace bdlc {

constexpr uint32_t kLightDataVersion = 10;  // 10: subsurface entries (VPL kind, root, node flag)

std::string SerializeLightData(const VplSet& vpls, const LightTree& tree);
// Throws InputError naming what is wrong (magic, version, size, checksum).
void DeserializeLightData(std::string_view blob, VplSet* vpls, LightTree* tree);

}  // namespace bdlc
