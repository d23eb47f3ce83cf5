// Infinite lights: uniform (`constant`) or a latitude-longitude environment
// map (`envmap`) with importance sampling by luminance × sin θ.
//
// Map convention (Mitsuba's): in the light's local frame, +y is up;
// u = atan2(x, -z) / 2π (wrapped to [0, 1)), v = acos(y) / π.
#pragma once

#include <memory>

#include "renderer/core/transform.h"
#include "renderer/image/image.h"
#include "renderer/lights/light.h"
#include "renderer/sampling/distribution.h"

namespace bdlc {

class ConstantLight final : public Light {
 public:
  explicit ConstantLight(Color radiance) : Light(Kind::kInfinite), L_(radiance) {}
  void Prepare(const Vec3& center, float radius) override {
    center_ = center;
    radius_ = radius;
  }
  LightSample SampleLi(const Vec3& ref, Vec2 u) const override;
  Color Background(const Vec3& d) const override { return L_; }
  float PdfBackground(const Vec3& d) const override;
  float InfiniteVplAlpha() const override { return kPi * radius_ * radius_; }
  Color Power() const override { return L_ * (4 * kPi * kPi * radius_ * radius_); }
  EmissionSample SampleLe(Vec2 u_pos, Vec2 u_dir) const override;
  EmissionPdf PdfLe(const Vec3& n, const Vec3& d) const override;

 private:
  Color L_;
  Vec3 center_;
  float radius_ = 1;
};

class EnvironmentMapLight final : public Light {
 public:
  EnvironmentMapLight(Image image, const Transform& to_world, float scale);
  void Prepare(const Vec3& center, float radius) override {
    center_ = center;
    radius_ = radius;
  }
  LightSample SampleLi(const Vec3& ref, Vec2 u) const override;
  Color Background(const Vec3& d) const override;
  float PdfBackground(const Vec3& d) const override;
  float InfiniteVplAlpha() const override { return kPi * radius_ * radius_; }
  Color Power() const override;
  EmissionSample SampleLe(Vec2 u_pos, Vec2 u_dir) const override;
  EmissionPdf PdfLe(const Vec3& n, const Vec3& d) const override;

 private:
  Vec2 DirectionToUv(const Vec3& world_dir) const;
  Vec3 UvToDirection(Vec2 uv) const;
  Color Lookup(Vec2 uv) const;  // bilinear

  Image image_;
  Transform to_world_, to_local_;
  float scale_;
  Distribution2D distribution_;
  Color average_;
  Vec3 center_;
  float radius_ = 1;
};

}  // namespace bdlc
