// Rays through media and index-matched boundaries (MEDIA.md §1): what a
// segment between two points transmits, crossing null surfaces and the
// media between them, and which medium a ray is in after a surface.
// Only scenes with media use these (Scene::has_media()).
#pragma once

#include "renderer/core/rng.h"
#include "renderer/core/render_counters.h"
#include "renderer/scene/scene.h"

namespace bdlc {

// The medium a ray leaving the surface of `hit` along `d` is in: the
// side's, where the shape is a medium transition; `current` otherwise.
inline int MediumAfter(const Scene& scene, const SurfaceHit& hit, const Vec3& d, int current) {
  const Shape& s = scene.shapes()[hit.shape];
  return s.IsMediumTransition() ? s.MediumToward(d, hit.ng) : current;
}

// Whether a ray travelling along `d` in `current` may reach `hit`: a
// transition must be met from the side whose medium the ray is in
// (Mitsuba 0.6's consistency rule; such a ray transmits nothing).
inline bool MediumConsistent(const Scene& scene, const SurfaceHit& hit, const Vec3& d, int current) {
  const Shape& s = scene.shapes()[hit.shape];
  return !s.IsMediumTransition() || s.MediumToward(-d, hit.ng) == current;
}

// Transmittance from `origin` (already offset off its surface) toward
// `target`, starting in `medium`: 0 when a surface with a BSDF is in the
// way, else the product of the media's estimates over the pieces between
// null boundaries. `to_infinity`: the light is at infinity in the
// direction of `target`, so the last piece does not end there.
Color TransmittanceAlong(const Scene& scene, const Vec3& origin, const Vec3& target, int medium,
                         bool to_infinity, Sampler& sampler, RenderCounters* counters);

}  // namespace bdlc
