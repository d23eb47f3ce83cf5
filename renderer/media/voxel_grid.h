// A voxel grid as Mitsuba's binary `.vol` files store it (MEDIA.md §1,
// Mitsuba 0.6 `src/volume/gridvolume.cpp`): a 48-byte little-endian header
// ("VOL", version 3, encoding, x/y/z resolution, channels, the bounding box
// in volume space), then the values with x fastest:
// data[((z·yres + y)·xres + x)·channels + c].
//
// Encodings read: 1 float32, 3 uint8 (value / 255), 4 quantised directions
// (two bytes per voxel, θ = πi/255, φ = 2πj/255; i = 255 is "no direction",
// the zero vector), decoded to three channels. float16 (2) is refused, as
// both Mitsubas refuse it. Decoding never trusts the header: a size that
// disagrees with the file, an empty box, a non-finite value or a grid of
// more than kMaxVoxels is an InputError naming the file and the field.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "renderer/core/vec.h"

namespace bdlc {

struct VoxelGrid {
  // 2^31 values: 8 GiB of floats, beyond any scene these machines render.
  static constexpr uint64_t kMaxValues = uint64_t(1) << 31;

  int res[3] = {0, 0, 0};
  int channels = 1;
  Bounds3 bounds;  // volume space, as the file gives it
  std::vector<float> data;

  float At(int x, int y, int z, int c = 0) const {
    return data[((size_t(z) * res[1] + y) * res[0] + x) * channels + c];
  }
  float& At(int x, int y, int z, int c = 0) {
    return data[((size_t(z) * res[1] + y) * res[0] + x) * channels + c];
  }
  size_t voxels() const { return size_t(res[0]) * res[1] * res[2]; }
  // The largest value over the grid in channel c (0 for an empty grid).
  float Max(int c = 0) const;
};

// `name` is what errors call the bytes (the file's path).
VoxelGrid DecodeVolFile(const std::string& bytes, const std::string& name);
// The float32 encoding of `grid` (scene generators and tests write with it).
std::string EncodeVolFile(const VoxelGrid& grid);

}  // namespace bdlc
