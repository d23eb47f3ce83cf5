// Where a light path from a light at infinity starts: on a disk of the
// scene's bounding radius, facing the light, entering along -toward_light.
#pragma once

#include "renderer/core/frame.h"
#include "renderer/lights/light.h"
#include "renderer/sampling/warp.h"

namespace bdlc {

// `radiance` arrives from `toward_light`, chosen with solid-angle density
// `pdf_dir`; `u_disk` picks the point on the entry disk.
inline EmissionSample InfiniteEmission(const Vec3& toward_light, Color radiance, float pdf_dir,
                                       const Vec3& center, float radius, Vec2 u_disk) {
  EmissionSample e;
  if (!(pdf_dir > 0)) return e;
  Frame f = Frame::FromNormal(toward_light);
  Vec2 disk = SquareToDisk(u_disk) * radius;
  e.p = center + toward_light * radius + f.s * disk.x + f.t * disk.y;
  e.n = toward_light;
  e.d = -toward_light;
  e.weight = radiance * (kPi * radius * radius / pdf_dir);
  e.vpl_intensity = e.weight;
  e.vpl_alpha_d = kPi * radius * radius;  // as Light::InfiniteVplAlpha()
  e.pattern = EmitterPattern::kInfinite;
  e.valid = true;
  return e;
}

}  // namespace bdlc
