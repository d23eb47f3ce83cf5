// Scalar helpers shared by samplers, BSDFs and lights.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>
#include <cstdint>

namespace bdlc {

inline float SafeSqrt(float x) { return std::sqrt(std::max(0.f, x)); }
inline float SafeAcos(float x) { return std::acos(std::clamp(x, -1.f, 1.f)); }
inline float Sqr(float x) { return x * x; }
inline float Lerp(float t, float a, float b) { return a + t * (b - a); }

// Power heuristic with exponent 2 (Veach 1997), written to stay finite when
// either pdf is infinite or both are zero.
inline float PowerHeuristic(float pdf_a, float pdf_b) {
  if (std::isinf(pdf_a)) return 1.f;
  float a = pdf_a * pdf_a, b = pdf_b * pdf_b;
  return a > 0 ? a / (a + b) : 0.f;
}

inline uint32_t FloatAsBits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}
inline float BitsAsFloat(uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

}  // namespace bdlc
