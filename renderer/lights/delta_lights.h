// Lights that no ray can hit: point, spot and directional.
#pragma once

#include "renderer/core/frame.h"
#include "renderer/lights/light.h"

namespace bdlc {

class PointLight final : public Light {
 public:
  PointLight(Vec3 position, Color intensity) : Light(Kind::kDelta), p_(position), I_(intensity) {}
  LightSample SampleLi(const Vec3& ref, Vec2 u) const override;
  Color Power() const override { return I_ * (4 * kPi); }
  EmissionSample SampleLe(Vec2 u_pos, Vec2 u_dir) const override;
  EmissionPdf PdfLe(const Vec3& n, const Vec3& d) const override;

 private:
  Vec3 p_;
  Color I_;
};

// Mitsuba's spot: full intensity inside beam_width, falling off linearly in
// angle to zero at cutoff_angle, about the +z axis of `frame`.
class SpotLight final : public Light {
 public:
  SpotLight(Vec3 position, Frame frame, Color intensity, float cutoff_deg, float beam_deg);
  LightSample SampleLi(const Vec3& ref, Vec2 u) const override;
  Color Power() const override;
  EmissionSample SampleLe(Vec2 u_pos, Vec2 u_dir) const override;
  EmissionPdf PdfLe(const Vec3& n, const Vec3& d) const override;
  float Falloff(const Vec3& local_dir) const;
  // ∫ Falloff dω over the sphere [sr].
  float FalloffIntegral() const { return falloff_integral_; }
  const Frame& frame() const { return frame_; }
  // cos of the cutoff angle: no light leaves outside it.
  float cos_cutoff() const { return cos_cutoff_; }

 private:
  Vec3 p_;
  Frame frame_;
  Color I_;
  float cutoff_, beam_, cos_cutoff_, cos_beam_, falloff_integral_;
};

// Parallel light travelling along `direction`, irradiance on a surface
// perpendicular to it.
class DirectionalLight final : public Light {
 public:
  DirectionalLight(Vec3 direction, Color irradiance)
      : Light(Kind::kDelta), d_(Normalize(direction)), E_(irradiance) {}
  bool AtInfinity() const override { return true; }
  void Prepare(const Vec3& center, float radius) override {
    center_ = center;
    radius_ = radius;
  }
  LightSample SampleLi(const Vec3& ref, Vec2 u) const override;
  Color Power() const override { return E_ * (kPi * radius_ * radius_); }
  EmissionSample SampleLe(Vec2 u_pos, Vec2 u_dir) const override;
  EmissionPdf PdfLe(const Vec3& n, const Vec3& d) const override;

 private:
  Vec3 d_;
  Color E_;
  Vec3 center_;
  float radius_ = 1;
};

}  // namespace bdlc
