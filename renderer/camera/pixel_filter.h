// Reconstruction filters, applied by filter importance sampling: each
// camera sample's position within its pixel is drawn from the filter, and a
// pixel is the plain mean of its own samples. A pixel therefore depends on
// its samples only, which keeps tiles independent and bit-reproducible.
// Radii follow Mitsuba: box 0.5, tent 1, gaussian 4σ with σ = 0.5.
#pragma once

#include <string>

#include "renderer/core/vec.h"
#include "renderer/sampling/distribution.h"

namespace bdlc {

class PixelFilter {
 public:
  enum class Type { kBox, kTent, kGaussian };

  static PixelFilter Box(float radius = 0.5f);
  static PixelFilter Tent(float radius = 1.f);
  static PixelFilter Gaussian(float stddev = 0.5f);

  Type type() const { return type_; }
  float radius() const { return radius_; }
  // Offset from the pixel centre, in pixels, distributed as the filter.
  Vec2 Sample(Vec2 u) const;
  // e.g. "gaussian(stddev=0.5, radius=2)", recorded in the EXR header.
  std::string Describe() const;

 private:
  PixelFilter(Type type, float radius, float stddev);
  float Sample1D(float u) const;

  Type type_;
  float radius_, stddev_;
  Distribution1D table_;  // gaussian only
};

}  // namespace bdlc
