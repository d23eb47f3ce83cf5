// A rendering method, per pixel. Implementations are immutable and
// thread-safe: RenderPixel may run concurrently for different pixels.
#pragma once

#include <cstdint>
#include <string>

#include "renderer/core/render_counters.h"
#include "renderer/core/rng.h"
#include "renderer/core/vec.h"

namespace bdlc {

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual std::string name() const = 0;
  // The pixel's value: the mean of its samples, each seeded from
  // (frame seed, pixel, sample index) so the result does not depend on the
  // order in which pixels are rendered.
  virtual Color RenderPixel(int x, int y, RenderCounters* counters) const = 0;
};

}  // namespace bdlc
