// The sRGB transfer curve (IEC 61966-2-1) both ways, on values in [0, 1]:
// for <srgb> scene values, 8-bit textures, and PNG output.
#pragma once

#include <algorithm>
#include <cmath>

namespace bdlc {

inline float SrgbToLinear(float v) {
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

// Clamps to [0, 1] first.
inline float LinearToSrgb(float v) {
  v = std::clamp(v, 0.f, 1.f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;
}

}  // namespace bdlc
