// Warps from the unit square to common domains, each with its pdf.
// Directions are in a local frame with z up unless stated otherwise.
#pragma once

#include "renderer/core/math.h"
#include "renderer/core/vec.h"

namespace bdlc {

// Concentric map of Shirley & Chiu 1997: low distortion, continuous.
inline Vec2 SquareToDisk(Vec2 u) {
  float a = 2 * u.x - 1, b = 2 * u.y - 1;
  if (a == 0 && b == 0) return {0, 0};
  float r, phi;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = (kPi / 4) * (b / a);
  } else {
    r = b;
    phi = kPi / 2 - (kPi / 4) * (a / b);
  }
  return {r * std::cos(phi), r * std::sin(phi)};
}

inline Vec3 SquareToCosineHemisphere(Vec2 u) {
  Vec2 d = SquareToDisk(u);
  return {d.x, d.y, SafeSqrt(1 - d.x * d.x - d.y * d.y)};
}
inline float CosineHemispherePdf(const Vec3& w) { return w.z > 0 ? w.z * kInvPi : 0.f; }

inline Vec3 SquareToUniformSphere(Vec2 u) {
  float z = 1 - 2 * u.x;
  float r = SafeSqrt(1 - z * z);
  float phi = 2 * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}
constexpr float UniformSpherePdf() { return kInv4Pi; }

inline Vec3 SquareToUniformHemisphere(Vec2 u) {
  float z = u.x;
  float r = SafeSqrt(1 - z * z);
  float phi = 2 * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}
constexpr float UniformHemispherePdf() { return kInv2Pi; }

// Uniform over the cone of directions within acos(cos_max) of +z.
inline Vec3 SquareToUniformCone(Vec2 u, float cos_max) {
  float z = 1 - u.x * (1 - cos_max);
  float r = SafeSqrt(1 - z * z);
  float phi = 2 * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}
inline float UniformConePdf(float cos_max) { return 1.f / (2 * kPi * (1 - cos_max)); }

// Barycentrics (b1, b2) uniform over a triangle; b0 = 1 - b1 - b2.
// The square-root-free map of Heitz 2019 keeps strata intact.
inline Vec2 SquareToTriangle(Vec2 u) {
  float b0, b1;
  if (u.y > u.x) {
    b0 = u.x / 2;
    b1 = u.y - b0;
  } else {
    b1 = u.y / 2;
    b0 = u.x - b1;
  }
  return {b0, b1};
}

}  // namespace bdlc
