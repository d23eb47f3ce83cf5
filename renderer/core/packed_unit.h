// A unit vector in 32 bits: the octahedral map (Meyer et al. 2010; survey by
// Cigolle et al. 2014) with 16-bit signed-normalised coordinates. Angular
// error below 1e-4 rad, the axes exact. VPLs carry four directions, so this
// is what keeps a VPL record small enough for 10^6 of them to broadcast.
#pragma once

#include <cmath>
#include <cstdint>

#include "renderer/core/vec.h"

namespace bdlc {

class PackedUnit {
 public:
  constexpr PackedUnit() = default;
  PackedUnit(const Vec3& v) { *this = v; }  // NOLINT: stands in for a Vec3

  PackedUnit& operator=(const Vec3& v) {
    float l1 = std::abs(v.x) + std::abs(v.y) + std::abs(v.z);
    float u = l1 > 0 ? v.x / l1 : 0, w = l1 > 0 ? v.y / l1 : 0;
    if (v.z < 0) {  // fold the lower hemisphere over the diagonals
      float fu = (1 - std::abs(w)) * (u >= 0 ? 1.f : -1.f);
      float fw = (1 - std::abs(u)) * (w >= 0 ? 1.f : -1.f);
      u = fu, w = fw;
    }
    bits_ = uint32_t(uint16_t(Quantise(u))) | uint32_t(uint16_t(Quantise(w))) << 16;
    return *this;
  }

  operator Vec3() const {  // NOLINT: reads like the Vec3 it stores
    float u = float(int16_t(bits_ & 0xffff)) / 32767.f;
    float w = float(int16_t(bits_ >> 16)) / 32767.f;
    float z = 1 - std::abs(u) - std::abs(w);
    if (z < 0) {
      float fu = (1 - std::abs(w)) * (u >= 0 ? 1.f : -1.f);
      float fw = (1 - std::abs(u)) * (w >= 0 ? 1.f : -1.f);
      u = fu, w = fw;
    }
    return Normalize(Vec3(u, w, z));
  }

  uint32_t bits() const { return bits_; }
  static PackedUnit FromBits(uint32_t bits) {
    PackedUnit p;
    p.bits_ = bits;
    return p;
  }

 private:
  static int16_t Quantise(float x) {
    return int16_t(std::lround(std::fmax(-1.f, std::fmin(1.f, x)) * 32767.f));
  }

  uint32_t bits_ = 0;
};

}  // namespace bdlc
