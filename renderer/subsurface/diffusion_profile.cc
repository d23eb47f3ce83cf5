#include "renderer/subsurface/diffusion_profile.h"

#include <algorithm>
#include <cmath>

namespace bdlc {
namespace {

// −ln(1 − u) for u in [0, 1): an exponential of mean 1, finite.
float Exponential(float u) { return -std::log1p(-u); }

}  // namespace

DiffusionProfile::DiffusionProfile(ProfileShape shape, const Color& radius)
    : shape_(shape), radius_(radius) {}

float DiffusionProfile::Eval(float r, int c) const {
  float l = radius_[c];
  if (shape_ == ProfileShape::kExponential) return std::exp(-r / l) / (2 * kPi * l * l);
  r = std::max(r, 1e-6f * l);
  return (std::exp(-r / l) + std::exp(-r / (3 * l))) / (8 * kPi * l * r);
}

float DiffusionProfile::RadiusPdf(float r, int c) const {
  if (!(r >= 0)) return 0;
  float l = radius_[c], x = r / l;
  if (shape_ == ProfileShape::kExponential) return x * x * std::exp(-x) / (2 * l);
  return (std::exp(-x) * (1 + x) + std::exp(-x / 3) * (1 + x / 3)) / (8 * l);
}

float DiffusionProfile::SampleRadius(int c, float u0, float u1, float u2) const {
  float l = radius_[c];
  // Gamma(3, ℓ): the sum of three exponentials of mean ℓ.
  if (shape_ == ProfileShape::kExponential) return l * (Exponential(u0) + Exponential(u1) + Exponential(u2));
  // Gamma(1, d), Gamma(2, d), Gamma(1, 3d), Gamma(2, 3d) with weights 1/8, 1/8, 3/8, 3/8.
  float scale = u0 < 0.25f ? l : 3 * l;
  bool two = u0 < 0.25f ? u0 >= 0.125f : u0 >= 0.625f;
  return scale * (Exponential(u1) + (two ? Exponential(u2) : 0.f));
}

float DiffusionProfile::HitDensity(float r) const {
  return (Eval(r, 0) + Eval(r, 1) + Eval(r, 2)) / 6;
}

}  // namespace bdlc
