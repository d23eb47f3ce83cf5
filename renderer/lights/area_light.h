// Diffuse area emitter on a shape: constant radiance into the hemisphere of
// the geometric normal (one-sided, as Mitsuba's `area` emitter).
#pragma once

#include "renderer/lights/light.h"
#include "renderer/sampling/distribution.h"
#include "renderer/geometry/shape.h"

namespace bdlc {

class AreaLight final : public Light {
 public:
  AreaLight(const Shape* shape, Color radiance);

  LightSample SampleLi(const Vec3& ref, Vec2 u) const override;
  Color Emitted(const SurfaceHit& hit, const Vec3& w) const override;
  float PdfLi(const Vec3& ref, const SurfaceHit& hit) const override;
  Color Power() const override;
  EmissionSample SampleLe(Vec2 u_pos, Vec2 u_dir) const override;
  EmissionPdf PdfLe(const Vec3& n, const Vec3& d) const override;

  Color radiance() const { return radiance_; }
  float area() const { return area_; }

  struct SurfaceSample {
    Vec3 p, n, p_error;
  };
  // Uniform by area over the shape; density 1/area().
  SurfaceSample SampleSurface(Vec2 u) const;

 private:
  const Shape* shape_;
  Color radiance_;
  float area_ = 0;
  Distribution1D triangles_;  // by area, meshes only
};

}  // namespace bdlc
