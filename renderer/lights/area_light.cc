#include "renderer/lights/area_light.h"

#include <algorithm>
#include <cmath>

#include "renderer/core/frame.h"
#include "renderer/sampling/warp.h"

namespace bdlc {

AreaLight::AreaLight(const Shape* shape, Color radiance)
    : Light(Kind::kArea), shape_(shape), radiance_(radiance) {
  if (const TriangleMesh* m = shape->mesh()) {
    std::vector<float> areas(m->TriangleCount());
    for (size_t t = 0; t < areas.size(); ++t) areas[t] = m->TriangleArea(t);
    triangles_ = Distribution1D(areas);
    area_ = float(triangles_.total());
  } else {
    area_ = shape->Area();
  }
}

AreaLight::SurfaceSample AreaLight::SampleSurface(Vec2 u) const {
  if (const Sphere* s = shape_->sphere()) {
    Vec3 d = SquareToUniformSphere(u);
    return {s->center + d * s->radius, s->flip_normals ? -d : d, SpherePointError(s->center, d * s->radius)};
  }
  const TriangleMesh& m = *shape_->mesh();
  float ux;
  size_t tri = triangles_.Sample(u.x, &ux);
  Vec2 b = SquareToTriangle(Vec2(ux, u.y));
  const Vec3& p0 = m.positions[m.indices[3 * tri]];
  const Vec3& p1 = m.positions[m.indices[3 * tri + 1]];
  const Vec3& p2 = m.positions[m.indices[3 * tri + 2]];
  float b0 = 1 - b.x - b.y;
  Vec3 p = p0 * b0 + p1 * b.x + p2 * b.y;
  return {p, Normalize(Cross(p1 - p0, p2 - p0)), TrianglePointError(p0, p1, p2, b0, b.x, b.y)};
}

LightSample AreaLight::SampleLi(const Vec3& ref, Vec2 u) const {
  SurfaceSample s = SampleSurface(u);
  Vec3 to_light = s.p - ref;
  float dist2 = LengthSquared(to_light);
  if (!(dist2 > 0)) return {};
  float dist = std::sqrt(dist2);
  Vec3 wi = to_light / dist;
  float cos_l = -Dot(s.n, wi);
  if (!(cos_l > 0)) return {};
  LightSample ls;
  ls.radiance = radiance_;
  ls.wi = wi;
  // Push the target off the emitter toward ref so the shadow ray does not
  // hit the emitter itself.
  ls.p = OffsetRayOrigin(s.p, s.p_error, s.n, -wi);
  ls.n = s.n;
  ls.distance = dist;
  ls.pdf = dist2 / (cos_l * area_);
  return ls;
}

Color AreaLight::Emitted(const SurfaceHit& hit, const Vec3& w) const {
  return Dot(hit.ng, w) > 0 ? radiance_ : Color();
}

float AreaLight::PdfLi(const Vec3& ref, const SurfaceHit& hit) const {
  Vec3 d = hit.p - ref;
  float dist2 = LengthSquared(d);
  float cos_l = AbsDot(hit.ng, d) / std::sqrt(dist2);
  if (!(cos_l > 0) || !(dist2 > 0)) return 0;
  return dist2 / (cos_l * area_);
}

EmissionSample AreaLight::SampleLe(Vec2 u_pos, Vec2 u_dir) const {
  SurfaceSample s = SampleSurface(u_pos);
  EmissionSample e;
  Vec3 local = SquareToCosineHemisphere(u_dir);
  if (!(local.z > 0)) return e;
  const Vec3& n = s.n;
  e.p = s.p;
  e.p_error = s.p_error;
  e.n = n;
  e.d = Frame::FromNormal(n).ToWorld(local);
  // Le cos / (pdf_pos · cos/π): the cosine cancels.
  e.weight = radiance_ * (kPi * area_);
  e.vpl_intensity = e.weight;
  e.vpl_alpha_d = kPi;
  e.pattern = EmitterPattern::kCosine;
  e.valid = true;
  return e;
}

EmissionPdf AreaLight::PdfLe(const Vec3& n, const Vec3& d) const {
  return {1 / area_, std::max(0.f, Dot(n, d)) * kInvPi};
}

Color AreaLight::Power() const { return radiance_ * (kPi * area_); }

}  // namespace bdlc
