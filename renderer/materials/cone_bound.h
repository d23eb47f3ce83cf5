// Helpers for bounding a BSDF over a cone of directions: the building block
// of the material (M) and directionality (D) bounds of lightcuts.
//
// A cone is (axis, half angle). All bounds are upper bounds of the maximum
// over the cone, never estimates: lightcuts' error bounds rely on it.
#pragma once

#include <algorithm>
#include <cmath>

#include "renderer/core/math.h"
#include "renderer/core/vec.h"

namespace bdlc {

struct Cone {
  Vec3 axis;        // unit
  float half = 0;   // half angle in radians, in [0, π]
};

// Angle between unit vectors, precise near 0 and π.
inline float AngleBetween(const Vec3& a, const Vec3& b) {
  return std::atan2(Length(Cross(a, b)), Dot(a, b));
}

// The smallest angle between direction `d` and any direction of the cone.
inline float MinAngleTo(const Cone& c, const Vec3& d) {
  return std::max(0.f, AngleBetween(c.axis, d) - c.half);
}

// Maximum of cos(angle to `d`) over the cone, clamped to ≥ 0.
inline float MaxCosTo(const Cone& c, const Vec3& d) {
  float a = MinAngleTo(c, d);
  return a >= 0.5f * kPi ? 0.f : std::cos(a);
}

// The cone of half vectors normalize(wo + wi) for wi in `c` (wo fixed,
// unit). The half-vector map stretches angles by at most 1 / (2 cos θd),
// θd half the angle between wo and wi; returns false when no useful cone
// exists (wi can be nearly opposite to wo).
// `cos_d_min`, when given, receives the smallest cos θd over the cone.
inline bool HalfVectorCone(const Vec3& wo, const Cone& c, Cone* h, float* cos_d_min = nullptr) {
  float theta_d_max = 0.5f * (AngleBetween(wo, c.axis) + c.half);
  if (theta_d_max >= 0.49f * kPi) return false;
  if (cos_d_min) *cos_d_min = std::cos(theta_d_max);
  Vec3 sum = wo + c.axis;
  float len = Length(sum);
  if (!(len > 0)) return false;
  h->axis = sum / len;
  // Slightly widened: float rounding in axis and angles.
  h->half = std::min(kPi, c.half / (2 * std::cos(theta_d_max)) * 1.0001f + 1e-6f);
  return true;
}

// Upper bound over θ ≥ θmin of exp(-tan²θ / α²) / cos⁴θ, the shape shared by
// Beckmann and the balanced Ward lobe. Increasing in tan²θ up to 2α² − 1.
inline float MaxGaussianLobeOverCos4(float theta_min, float alpha) {
  if (theta_min >= 0.5f * kPi) return 0;
  float t_min = Sqr(std::tan(theta_min));
  float t = std::max(t_min, 2 * alpha * alpha - 1);
  return std::exp(-t / (alpha * alpha)) * Sqr(1 + t);
}

}  // namespace bdlc
