// What every light at infinity shares (constant, environment map, sun
// disc): the scene's bounding sphere, known after Prepare, and the disk of
// its radius facing the light through which the light's paths enter.
#pragma once

#include "renderer/core/frame.h"
#include "renderer/lights/light.h"
#include "renderer/sampling/warp.h"

namespace bdlc {

class InfiniteLight : public Light {
 public:
  InfiniteLight() : Light(Kind::kInfinite) {}

  void Prepare(const Vec3& center, float radius) override {
    center_ = center;
    radius_ = radius;
  }
  float InfiniteVplAlpha() const override { return kPi * radius_ * radius_; }
  // A path travelling along d comes from the light's direction -d.
  EmissionPdf PdfLe(const Vec3&, const Vec3& d) const override {
    return {1 / (kPi * radius_ * radius_), PdfBackground(-d)};
  }

 protected:
  // `radiance` arriving at `ref` from the unit direction `wi`, chosen with
  // solid-angle density `pdf`.
  LightSample SampleToward(const Vec3& ref, const Vec3& wi, Color radiance, float pdf) const {
    LightSample ls;
    ls.wi = wi;
    ls.radiance = radiance;
    ls.distance = kInfinity;
    ls.p = ref + wi * (2 * radius_);
    ls.pdf = pdf;
    return ls;
  }

  // A light path whose light arrives from `toward_light` (density
  // `pdf_dir`), entering at the point of the disk `u_disk` picks.
  EmissionSample EmissionToward(const Vec3& toward_light, Color radiance, float pdf_dir, Vec2 u_disk) const {
    EmissionSample e;
    if (!(pdf_dir > 0)) return e;
    Frame f = Frame::FromNormal(toward_light);
    Vec2 disk = SquareToDisk(u_disk) * radius_;
    e.p = center_ + toward_light * radius_ + f.s * disk.x + f.t * disk.y;
    e.n = toward_light;
    e.d = -toward_light;
    e.weight = radiance * (kPi * radius_ * radius_ / pdf_dir);
    e.vpl_intensity = e.weight;
    e.vpl_alpha_d = InfiniteVplAlpha();
    e.pattern = EmitterPattern::kInfinite;
    e.valid = true;
    return e;
  }

  Vec3 center_;
  float radius_ = 1;
};

}  // namespace bdlc
