// A rendering method, per pixel. Implementations are immutable and
// thread-safe: RenderPixel may run concurrently for different pixels.
#pragma once

#include <cstdint>
#include <string>

#include "renderer/core/vec.h"

namespace bdlc {

// Work counters, summed over pixels, tiles and workers.
struct RenderCounters {
  uint64_t camera_samples = 0;
  uint64_t rays = 0;         // closest-hit queries
  uint64_t shadow_rays = 0;  // any-hit queries
  uint64_t nonfinite_samples = 0;

  RenderCounters& operator+=(const RenderCounters& o) {
    camera_samples += o.camera_samples;
    rays += o.rays;
    shadow_rays += o.shadow_rays;
    nonfinite_samples += o.nonfinite_samples;
    return *this;
  }
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual std::string name() const = 0;
  // The pixel's value: the mean of its samples, each seeded from
  // (frame seed, pixel, sample index) so the result does not depend on the
  // order in which pixels are rendered.
  virtual Color RenderPixel(int x, int y, RenderCounters* counters) const = 0;
};

// Random-number domains, so independent uses of one (seed, index) differ.
enum SamplerDomain : uint64_t { kCameraDomain = 1, kLightPathDomain = 2, kPrepassDomain = 3 };

}  // namespace bdlc
