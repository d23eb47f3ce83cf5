// Helpers for bounding a BSDF over a cone of directions (core/cone.h): the
// building block of the material (M) and directionality (D) bounds of
// lightcuts. All bounds are upper bounds of the maximum over the cone,
// never estimates: lightcuts' error bounds rely on it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "renderer/core/cone.h"
#include "renderer/core/math.h"
#include "renderer/core/vec.h"

namespace bdlc {

// How a glossy lobe's bound falls off with t = tan²(δ/2), δ the angle from
// the lobe's axis: like a Gaussian, exp(−rate t) (Phong, Ward, Beckmann), or
// rationally, ((1 + t)/(1 + rate t))² (GGX's polynomial tail). Both
// decrease in t for rate ≥ 1 (Gaussian: rate ≥ 0).
enum class LobeShape : uint8_t { kGaussian, kRational };
inline constexpr int kLobeShapes = 2;
inline float LobeFalloff(LobeShape shape, float rate, float t) {
  if (shape == LobeShape::kGaussian) return std::exp(-rate * t);
  return Sqr((1 + t) / (1 + rate * t));
}

// exp(-t/α²) (1 + t)² ≤ scale · exp(-rate · t) for every t ≥ 0: the
// Gaussian-over-cos⁴ shape of Beckmann and balanced Ward (t = tan²θ) as a
// pure Gaussian. (1 + t)² ≤ e^{2t} gives rate 1/α² − 2 up to α² = 1/4;
// beyond, rate 1/(2α²) and the largest (1 + t)² e^{−t/(2α²)}, at 1 + t = 4α².
struct GaussianLobe {
  float scale, rate;
};
inline GaussianLobe GaussianOverCos4AsGaussian(float alpha) {
  float a2 = alpha * alpha;
  if (a2 <= 0.25f) return {1.f, 1 / a2 - 2};
  return {Sqr(4 * a2) * std::exp(-(4 * a2 - 1) / (2 * a2)) * 1.0001f, 1 / (2 * a2)};
}

// Upper bound over θ ≥ θmin of exp(-tan²θ / α²) / cos⁴θ, the shape shared by
// Beckmann and the balanced Ward lobe. Increasing in tan²θ up to 2α² − 1.
// From tan²θmin (infinity: nothing beyond).
inline float MaxGaussianLobeOverCos4FromTan2(float tan2_min, float alpha) {
  if (!(tan2_min < kInfinity)) return 0;
  float t = std::max(tan2_min, 2 * alpha * alpha - 1);
  return std::exp(-t / (alpha * alpha)) * Sqr(1 + t);
}

}  // namespace bdlc
