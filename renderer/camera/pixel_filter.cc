#include "renderer/camera/pixel_filter.h"

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "renderer/core/math.h"

namespace bdlc {

PixelFilter::PixelFilter(Type type, float radius, float stddev)
    : type_(type), radius_(radius), stddev_(stddev) {
  if (type == Type::kGaussian) {
    // Tabulate the truncated Gaussian, shifted to reach zero at the radius
    // (Mitsuba's definition), finely enough that the tabulation error is far
    // below the sampling noise.
    constexpr int kBins = 1024;
    std::vector<float> w(kBins);
    float tail = std::exp(-radius * radius / (2 * stddev * stddev));
    for (int i = 0; i < kBins; ++i) {
      float x = radius * (2 * (i + 0.5f) / kBins - 1);
      w[i] = std::max(0.f, std::exp(-x * x / (2 * stddev * stddev)) - tail);
    }
    table_ = Distribution1D(w);
  }
}

PixelFilter PixelFilter::Box(float radius) { return PixelFilter(Type::kBox, radius, 0); }
PixelFilter PixelFilter::Tent(float radius) { return PixelFilter(Type::kTent, radius, 0); }
PixelFilter PixelFilter::Gaussian(float stddev) {
  return PixelFilter(Type::kGaussian, 4 * stddev, stddev);
}

float PixelFilter::Sample1D(float u) const {
  switch (type_) {
    case Type::kBox:
      return radius_ * (2 * u - 1);
    case Type::kTent:
      return u < 0.5f ? radius_ * (std::sqrt(2 * u) - 1) : radius_ * (1 - std::sqrt(2 - 2 * u));
    default:
      return radius_ * (2 * table_.SampleContinuous(u, nullptr) - 1);
  }
}

Vec2 PixelFilter::Sample(Vec2 u) const { return {Sample1D(u.x), Sample1D(u.y)}; }

std::string PixelFilter::Describe() const {
  switch (type_) {
    case Type::kBox:
      return fmt::format("box(radius={})", radius_);
    case Type::kTent:
      return fmt::format("tent(radius={})", radius_);
    default:
      return fmt::format("gaussian(stddev={}, radius={})", stddev_, radius_);
  }
}

}  // namespace bdlc
