// Infinite lights: uniform (`constant`) or a latitude-longitude environment
// map (`envmap`) with importance sampling by luminance × sin θ.
//
// Map convention (Mitsuba's): in the light's local frame, +y is up;
// u = atan2(x, -z) / 2π (wrapped to [0, 1)), v = acos(y) / π.
#pragma once

#include <memory>

#include "renderer/core/transform.h"
#include "renderer/image/image.h"
#include "renderer/lights/infinite_light.h"
#include "renderer/sampling/distribution.h"

namespace bdlc {

class ConstantLight final : public InfiniteLight {
 public:
  explicit ConstantLight(Color radiance) : L_(radiance) {}
  LightSample SampleLi(const Vec3& ref, Vec2 u) const override;
  Color Background(const Vec3& d) const override { return L_; }
  float PdfBackground(const Vec3& d) const override;
  Color Power() const override { return L_ * (4 * kPi * kPi * radius_ * radius_); }
  EmissionSample SampleLe(Vec2 u_pos, Vec2 u_dir) const override;

 private:
  Color L_;
};

class EnvironmentMapLight final : public InfiniteLight {
 public:
  EnvironmentMapLight(Image image, const Transform& to_world, float scale);
  LightSample SampleLi(const Vec3& ref, Vec2 u) const override;
  Color Background(const Vec3& d) const override;
  float PdfBackground(const Vec3& d) const override;
  Color Power() const override;
  EmissionSample SampleLe(Vec2 u_pos, Vec2 u_dir) const override;

 private:
  Vec2 DirectionToUv(const Vec3& world_dir) const;
  Vec3 UvToDirection(Vec2 uv) const;
  Color Lookup(Vec2 uv) const;  // bilinear

  Image image_;
  Transform to_world_, to_local_;
  float scale_;
  Distribution2D distribution_;
  Color average_;
};

}  // namespace bdlc
