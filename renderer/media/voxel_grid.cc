#include "renderer/media/voxel_grid.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "renderer/core/byte_io.h"
#include "renderer/core/error.h"

namespace bdlc {
namespace {

constexpr int kHeaderBytes = 48;
enum Encoding : int32_t { kFloat32 = 1, kFloat16 = 2, kUInt8 = 3, kDirection = 4 };

// Two bytes of encoding 4 as a unit vector, or zero for "no direction".
Vec3 DecodeDirection(uint8_t i, uint8_t j) {
  if (i == 255) return Vec3(0, 0, 0);
  float theta = kPi * i / 255.f, phi = 2 * kPi * j / 255.f;
  return {std::cos(phi) * std::sin(theta), std::sin(phi) * std::sin(theta), std::cos(theta)};
}

}  // namespace

float VoxelGrid::Max(int c) const {
  float m = 0;
  for (size_t i = c; i < data.size(); i += channels) m = std::max(m, data[i]);
  return m;
}

VoxelGrid DecodeVolFile(const std::string& bytes, const std::string& name) {
  if (bytes.size() < 4 || std::memcmp(bytes.data(), "VOL", 3) != 0)
    ThrowInputError(name, "not a grid volume: a .vol file starts with \"VOL\"");
  if (uint8_t(bytes[3]) != 3)
    ThrowInputError(name, "grid volume version {} (only version 3 exists)", int(uint8_t(bytes[3])));
  if (bytes.size() < kHeaderBytes)
    ThrowInputError(name, "truncated: {} bytes, shorter than the 48-byte header", bytes.size());
  ByteReader in(bytes, name);
  in.Take(4);
  int32_t encoding = in.Get<int32_t>();
  VoxelGrid grid;
  for (int& r : grid.res) r = in.Get<int32_t>();
  grid.channels = in.Get<int32_t>();
  Vec3 lo = in.GetVec3(), hi = in.GetVec3();

  if (encoding == kFloat16)
    ThrowInputError(name, "encoding 2 (float16) is not supported (nor by Mitsuba); write float32");
  if (encoding != kFloat32 && encoding != kUInt8 && encoding != kDirection)
    ThrowInputError(name, "unknown encoding {} (1 float32, 3 uint8, 4 directions)", encoding);
  for (int a = 0; a < 3; ++a)
    if (grid.res[a] < 1)
      ThrowInputError(name, "resolution {} x {} x {}: each must be at least 1", grid.res[0],
                      grid.res[1], grid.res[2]);
  if (grid.channels != 1 && grid.channels != 3 && grid.channels != 6)
    ThrowInputError(name, "{} channels (1, 3 or 6)", grid.channels);
  if (encoding == kDirection && grid.channels != 3)
    ThrowInputError(name, "encoding 4 (directions) needs 3 channels, not {}", grid.channels);
  uint64_t values = uint64_t(grid.res[0]) * grid.res[1] * grid.res[2] * grid.channels;
  if (values > VoxelGrid::kMaxValues)
    ThrowInputError(name, "resolution {} x {} x {} x {} channels: more than 2^31 values",
                    grid.res[0], grid.res[1], grid.res[2], grid.channels);
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(lo[a]) || !std::isfinite(hi[a]) || !(lo[a] < hi[a]))
      ThrowInputError(name, "bounding box ({}, {}) is empty or not finite", lo, hi);
  grid.bounds.lo = lo;
  grid.bounds.hi = hi;

  uint64_t per_voxel = encoding == kFloat32 ? 4 * grid.channels
                       : encoding == kUInt8 ? grid.channels
                                            : 2;
  uint64_t expect = kHeaderBytes + uint64_t(grid.voxels()) * per_voxel;
  if (bytes.size() != expect)
    ThrowInputError(name, "{} bytes, but its header ({} x {} x {}, {} channels, encoding {}) says {}",
                    bytes.size(), grid.res[0], grid.res[1], grid.res[2], grid.channels, encoding,
                    expect);

  grid.data.resize(values);
  const char* p = bytes.data() + kHeaderBytes;
  if (encoding == kFloat32) {
    std::memcpy(grid.data.data(), p, values * 4);
    for (size_t i = 0; i < values; ++i)
      if (!std::isfinite(grid.data[i])) {
        size_t v = i / grid.channels;
        ThrowInputError(name, "value {} at voxel ({}, {}, {}) channel {}", grid.data[i],
                        v % grid.res[0], v / grid.res[0] % grid.res[1],
                        v / (size_t(grid.res[0]) * grid.res[1]), i % grid.channels);
      }
  } else if (encoding == kUInt8) {
    for (size_t i = 0; i < values; ++i) grid.data[i] = uint8_t(p[i]) / 255.f;
  } else {
    for (size_t v = 0; v < grid.voxels(); ++v) {
      Vec3 d = DecodeDirection(uint8_t(p[2 * v]), uint8_t(p[2 * v + 1]));
      for (int c = 0; c < 3; ++c) grid.data[3 * v + c] = d[c];
    }
  }
  return grid;
}

std::string EncodeVolFile(const VoxelGrid& grid) {
  ByteWriter out;
  out.out = "VOL";
  out.Put(uint8_t(3));
  out.Put(int32_t(kFloat32));
  for (int r : grid.res) out.Put(int32_t(r));
  out.Put(int32_t(grid.channels));
  out.Put(grid.bounds.lo);
  out.Put(grid.bounds.hi);
  out.out.append(reinterpret_cast<const char*>(grid.data.data()), grid.data.size() * sizeof(float));
  return out.out;
}

}  // namespace bdlc
