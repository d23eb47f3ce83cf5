// Deterministic random numbers.
//
// Every random number in bdlc comes from a Sampler seeded by a tuple such as
// (frame seed, pixel, sample) or (frame seed, light path). The tuple is hashed
// into a PCG32 seed and stream, so the numbers a pixel sees do not depend on
// which thread, tile order or worker process renders it.
#pragma once

#include <cstdint>

#include <pcg_random.hpp>

#include "renderer/core/vec.h"

namespace bdlc {

// SplitMix64 finaliser: a fast bijective 64-bit mix.
constexpr uint64_t Mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
constexpr uint64_t HashCombine(uint64_t seed, uint64_t v) { return Mix64(seed ^ Mix64(v)); }

// Random-number domains, so independent uses of one (seed, index) differ.
enum SamplerDomain : uint64_t {
  kCameraDomain = 1,
  kLightPathDomain = 2,
  kPrepassDomain = 3,
  kVplAcceptanceDomain = 4,  // sensor points, and each VPL's acceptance
  kPairTransmittanceDomain = 5,  // ratio tracking along one VPS–VPL connection
  kEquiangularDomain = 6,  // equiangular vertices on an eye path's camera ray
};

class Sampler {
 public:
  // `domain` separates independent uses (camera paths, light paths, ...).
  Sampler(uint64_t frame_seed, uint64_t domain, uint64_t index, uint64_t sample)
      : rng_(HashCombine(HashCombine(frame_seed, domain), index), Mix64(sample)) {}

  // Uniform in [0, 1): 24 random mantissa bits, so 1 is never returned.
  float Next1D() { return static_cast<float>(rng_() >> 8) * 0x1p-24f; }
  Vec2 Next2D() {
    float a = Next1D();
    return {a, Next1D()};
  }
  uint32_t NextUInt() { return rng_(); }

 private:
  pcg32 rng_;
};

}  // namespace bdlc
