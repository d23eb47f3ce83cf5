// Work counters, summed over pixels, tiles and workers.
#pragma once

#include <cstdint>

namespace bdlc {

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

}  // namespace bdlc
