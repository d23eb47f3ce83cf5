// The sun as a light at infinity: a disc of uniform radiance subtending a
// cone of half-angle θ_s about the direction toward the sun.
//
// Sampled uniformly over its cone (every method: shadow rays, light paths,
// VPLs at infinity). The cone is tiny (θ_s ≈ 0.27° for the real sun), so it
// works with 1 − cos θ_s = 2 sin²(θ_s / 2), never with cos θ_s itself, whose
// float rounding would be a percent of the solid angle.
#pragma once

#include "renderer/core/frame.h"
#include "renderer/lights/infinite_light.h"

namespace bdlc {

class SunLight final : public InfiniteLight {
 public:
  // `toward_sun`: unit, world space; `half_angle` in (0, π/2) radians;
  // `radiance` of the disc [W/(m² sr)].
  SunLight(const Vec3& toward_sun, float half_angle, Color radiance);

  LightSample SampleLi(const Vec3& ref, Vec2 u) const override;
  Color Background(const Vec3& d) const override;
  float PdfBackground(const Vec3& d) const override;
  Color Power() const override { return L_ * (solid_angle_ * kPi * radius_ * radius_); }
  EmissionSample SampleLe(Vec2 u_pos, Vec2 u_dir) const override;

  float solid_angle() const { return solid_angle_; }

 private:
  bool InDisc(const Vec3& d) const;
  Vec3 SampleDirection(Vec2 u) const;

  Frame frame_;
  Color L_;
  float one_minus_cos_;  // 1 − cos θ_s
  float chord2_;         // |d − toward_sun|² at the disc's rim: 2 (1 − cos θ_s)
  float solid_angle_;    // 2π (1 − cos θ_s)
};

}  // namespace bdlc
