// Orthonormal frame: converts between world space and a local shading space
// whose z axis is the normal. All BSDFs work in that local space.
#pragma once

#include "renderer/core/vec.h"

namespace bdlc {

struct Frame {
  Vec3 s, t, n;

  Frame() : s(1, 0, 0), t(0, 1, 0), n(0, 0, 1) {}
  Frame(const Vec3& s_, const Vec3& t_, const Vec3& n_) : s(s_), t(t_), n(n_) {}

  // Branchless construction from a unit normal (Duff et al., JCGT 2017):
  // continuous everywhere except the sign flip, no NaN at the poles.
  static Frame FromNormal(const Vec3& n) {
    float sign = std::copysign(1.f, n.z);
    float a = -1.f / (sign + n.z);
    float b = n.x * n.y * a;
    return Frame(Vec3(1.f + sign * n.x * n.x * a, sign * b, -sign * n.x),
                 Vec3(b, sign + n.y * n.y * a, -n.y), n);
  }
  // Frame with `n` as normal and `s` as close to `tangent` as possible (for
  // anisotropic materials); falls back to FromNormal for a degenerate tangent.
  static Frame FromNormalTangent(const Vec3& n, const Vec3& tangent) {
    Vec3 s = tangent - n * Dot(n, tangent);
    float len2 = LengthSquared(s);
    if (!(len2 > 1e-12f)) return FromNormal(n);
    s = s / std::sqrt(len2);
    return Frame(s, Cross(n, s), n);
  }

  Vec3 ToLocal(const Vec3& v) const { return {Dot(v, s), Dot(v, t), Dot(v, n)}; }
  Vec3 ToWorld(const Vec3& v) const { return s * v.x + t * v.y + n * v.z; }
};

// Spherical helpers for directions in a local frame (z = normal).
inline float CosTheta(const Vec3& w) { return w.z; }
inline float AbsCosTheta(const Vec3& w) { return std::abs(w.z); }
inline float Cos2Theta(const Vec3& w) { return w.z * w.z; }
inline float Sin2Theta(const Vec3& w) { return std::max(0.f, 1.f - w.z * w.z); }
inline float Tan2Theta(const Vec3& w) { return Sin2Theta(w) / Cos2Theta(w); }
inline bool SameHemisphere(const Vec3& a, const Vec3& b) { return a.z * b.z > 0; }

}  // namespace bdlc
