// Cones of directions and the geometry lightcuts' bounds use on them: the
// angle from a direction to a cone, unions, the cone of half vectors.
//
// A cone is (axis, half angle). Used by materials and media alike.
#pragma once

#include <algorithm>
#include <cmath>

#include "renderer/core/math.h"
#include "renderer/core/vec.h"

namespace bdlc {

// A cone of directions, kept as the cosine and sine of its half angle so
// that the tests lightcuts makes millions of times need no trigonometry.
struct Cone {
  Vec3 axis{0, 0, 1};     // unit
  float cos_half = 1;     // half angle θ in [0, π]: cos θ and sin θ ≥ 0
  float sin_half = 0;

  static Cone FromAngle(const Vec3& axis, float half) {
    half = std::clamp(half, 0.f, kPi);
    // sin(float π) is −8.7e-8: kept ≥ 0, or Half() would read −π.
    return {axis, std::cos(half), std::max(0.f, std::sin(half))};
  }
  // A cone no wider than a hemisphere, from the sine of its half angle.
  static Cone FromSine(const Vec3& axis, float sin_half) {
    sin_half = std::clamp(sin_half, 0.f, 1.f);
    return {axis, std::sqrt(1 - sin_half * sin_half), sin_half};
  }
  static Cone Sphere() { return {Vec3(0, 0, 1), -1, 0}; }

  Cone Reversed() const { return {-axis, cos_half, sin_half}; }
  Cone WithAxis(const Vec3& a) const { return {a, cos_half, sin_half}; }
  float Half() const { return std::atan2(sin_half, cos_half); }
  bool IsSphere() const { return cos_half <= -1; }
  // Widened by `extra` radians (cos and sin of the angle sum).
  Cone Widened(float cos_extra, float sin_extra) const {
    // h + e ≥ π  ⇔  e ≥ π − h  ⇔  cos e ≤ −cos h.
    if (cos_extra + cos_half <= 0) return Sphere();
    return {axis, cos_half * cos_extra - sin_half * sin_extra,
            sin_half * cos_extra + cos_half * sin_extra};
  }
  Cone Widened(const Cone& other) const { return Widened(other.cos_half, other.sin_half); }
};

// Angle between unit vectors, precise near 0 and π.
inline float AngleBetween(const Vec3& a, const Vec3& b) {
  return std::atan2(Length(Cross(a, b)), Dot(a, b));
}

// The cosine and sine of θ − h, the angle from the unit `d` to the cone
// (θ from d to the axis, h the half angle), without trigonometry; false
// when d is inside the cone (the angle is 0). The sine is negative beyond π.
inline bool GapToCone(const Cone& c, const Vec3& d, float* cos_gap, float* sin_gap) {
  float cos_t = Dot(c.axis, d);
  if (cos_t >= c.cos_half) return false;
  float sin_t = Length(Cross(c.axis, d));
  *cos_gap = cos_t * c.cos_half + sin_t * c.sin_half;
  *sin_gap = sin_t * c.cos_half - cos_t * c.sin_half;
  return true;
}

// Maximum of cos(angle to the unit `d`) over the cone, clamped to ≥ 0.
inline float MaxCosTo(const Cone& c, const Vec3& d) {
  float cos_m, sin_m;
  if (!GapToCone(c, d, &cos_m, &sin_m)) return 1;
  return std::clamp(cos_m, 0.f, 1.f);
}

// The range [lo, hi] of cos(ω, d) over the directions ω of the cone.
inline void CosRangeTo(const Cone& c, const Vec3& d, float* lo, float* hi) {
  float cos_t = Dot(c.axis, d), sin_t = Length(Cross(c.axis, d));
  // Angles from d span [θ − h, θ + h] clipped to [0, π]; cos decreases there.
  *hi = cos_t >= c.cos_half ? 1.f : std::min(1.f, cos_t * c.cos_half + sin_t * c.sin_half);
  *lo = c.cos_half + cos_t <= 0 ? -1.f : std::max(-1.f, cos_t * c.cos_half - sin_t * c.sin_half);
}

// The smallest angle between direction `d` and any direction of the cone.
inline float MinAngleTo(const Cone& c, const Vec3& d) {
  float cos_m, sin_m;
  if (!GapToCone(c, d, &cos_m, &sin_m)) return 0;
  return std::max(0.f, std::atan2(sin_m, cos_m));
}

// A cone containing both (near the smallest one).
inline Cone ConeUnion(const Cone& c1, const Cone& c2) {
  if (c1.IsSphere() || c2.IsSphere()) return Cone::Sphere();
  // One inside the other (the common case: a flat surface's normals), without
  // trigonometry: θ + h_inner ≤ h_outer.
  float cos_t = Dot(c1.axis, c2.axis), sin_t = Length(Cross(c1.axis, c2.axis));
  Cone offset{c1.axis, cos_t, sin_t};
  Cone reach2 = offset.Widened(c2);  // θ + h2, as seen from axis 1
  if (!reach2.IsSphere() && reach2.cos_half >= c1.cos_half) return c1;
  Cone reach1 = offset.Widened(c1);  // θ + h1, as seen from axis 2
  if (!reach1.IsSphere() && reach1.cos_half >= c2.cos_half) return c2;
  float h1 = c1.Half(), h2 = c2.Half();
  float theta = AngleBetween(c1.axis, c2.axis);
  if (theta + h2 <= h1) return c1;
  if (theta + h1 <= h2) return c2;
  float h = 0.5f * (theta + h1 + h2);
  if (h >= kPi) return Cone::Sphere();
  // Rotate axis 1 toward axis 2 by h − h1 in their plane.
  Vec3 ortho = c2.axis - c1.axis * Dot(c1.axis, c2.axis);
  float len = Length(ortho);
  if (!(len > 1e-12f)) return Cone::FromAngle(c1.axis, h * 1.0001f);
  ortho = ortho / len;
  float r = h - h1;
  Vec3 axis = Normalize(c1.axis * std::cos(r) + ortho * std::sin(r));
  return Cone::FromAngle(axis, h * 1.0001f + 1e-6f);  // widened for rounding
}

// The cone of half vectors normalize(wo + wi) for wi in `c` (wo fixed,
// unit). The half-vector map stretches angles by at most 1 / (2 cos θd),
// θd half the angle between wo and wi; returns false when no useful cone
// exists (wi can be nearly opposite to wo).
// `cos_d_min`, when given, receives the smallest cos θd over the cone.
inline bool HalfVectorCone(const Vec3& wo, const Cone& c, Cone* h, float* cos_d_min = nullptr) {
  // θd ≤ (θ + h)/2, θ the angle from wo to the axis: cos θd from the
  // half-angle formula on cos(θ + h), no trigonometry.
  if (c.cos_half + Dot(wo, c.axis) <= 0) return false;  // θ + h ≥ π
  Cone reach = Cone{c.axis, Dot(wo, c.axis), Length(Cross(wo, c.axis))}.Widened(c);
  if (reach.IsSphere() || reach.cos_half <= std::cos(0.98f * kPi)) return false;  // θd ≥ 0.49 π
  float cos_d = std::sqrt(0.5f * (1 + reach.cos_half));
  if (cos_d_min) *cos_d_min = cos_d;
  Vec3 sum = wo + c.axis;
  float len = Length(sum);
  if (!(len > 0)) return false;
  // Slightly widened: float rounding in axis and angles.
  *h = Cone::FromAngle(sum / len, c.Half() / (2 * cos_d) * 1.0001f + 1e-6f);
  return true;
}

// tan² of the smallest angle between `d` and the cone; infinity from π/2 on.
inline float MinAngleTan2(const Cone& c, const Vec3& d) {
  float cos_m, sin_m;
  if (!GapToCone(c, d, &cos_m, &sin_m)) return 0;
  if (!(cos_m > 0)) return kInfinity;
  return std::max(0.f, sin_m) * std::max(0.f, sin_m) / (cos_m * cos_m);
}

// tan²(δ/2) of the smallest angle δ between `d` and the cone, from the
// sine and cosine of δ (precise for the tiny angles of sharp lobes); δ is
// capped at π/2 (the value 1), which only loosens a decreasing bound.
inline float MinAngleHalfTan2(const Cone& c, const Vec3& d) {
  float cos_m, sin_m;
  if (!GapToCone(c, d, &cos_m, &sin_m)) return 0;
  if (!(cos_m > 0)) return 1;
  return std::min(1.f, Sqr(std::max(0.f, sin_m) / (1 + cos_m)));
}

}  // namespace bdlc
