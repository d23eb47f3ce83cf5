// Image files as textures read them, with their channels and their values
// as stored: PNG, JPEG, TGA and BMP (8 or 16 bit, stb_image), Radiance HDR
// (stb_image) and OpenEXR (half or float, OpenEXR). Which format a file is
// comes from its bytes, not its name.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bdlc {

struct BitmapFile {
  int width = 0, height = 0;
  // 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA.
  int channels = 0;
  // HDR and EXR hold linear values; the others integers scaled to [0, 1],
  // still encoded (sRGB or a gamma: the texture decides).
  bool linear = false;
  int bits = 8;  // per channel as stored: 8, 16 or 32 (float; half EXR reads as 32)
  std::vector<float> values;  // row-major from the top row, `channels` per texel

  float at(int x, int y, int c) const {
    return values[(size_t(y) * size_t(width) + size_t(x)) * size_t(channels) + size_t(c)];
  }
};

// The largest texture accepted, in texels: 2^26 (8192²), 1 GB of RGB floats
// with its mip chain. More would exhaust a worker's memory, and a header
// claiming it must not make the decoder try.
inline constexpr uint64_t kMaxBitmapTexels = uint64_t(1) << 26;

// Throws InputError naming `path` and what is wrong: missing, empty,
// truncated or corrupt, of a format not listed above, larger than
// kMaxBitmapTexels, or holding a non-finite value.
BitmapFile ReadBitmapFile(const std::string& path);
// The same from the file's bytes; `name` is what errors call it.
BitmapFile DecodeBitmapFile(const std::string& bytes, const std::string& name);

}  // namespace bdlc
