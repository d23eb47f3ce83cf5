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

// A ray leaving the surface of `hit` along the unit `d` through media. It
// starts on the surface itself, its tmin past the hit's error bound: a ray
// spawned from the offset origin instead would skip the medium between
// surface and offset, which on large meshes is millimetres thick (a
// measurable loss in dense media, pinned by the slab test). At grazing
// angles, where tmin would reach far along the ray, the offset origin.
inline Ray MediumRay(const SurfaceHit& hit, const Vec3& d) {
  Vec3 o = hit.SpawnOrigin(d);
  float cos = std::abs(Dot(d, hit.ng));
  if (!(cos > 1e-3f)) return Ray{o, d};
  return Ray{hit.p, d, std::abs(Dot(o - hit.p, hit.ng)) / cos * 1.0001f, kInfinity};
}

// A path's next vertex, found through media and index-matched boundaries.
struct MediumStep {
  enum class Kind : uint8_t { kSurface, kMedium, kEscaped, kEnd };
  Kind kind = Kind::kEnd;
  SurfaceHit hit;       // kSurface: the hit (it has a BSDF); kMedium: hit.p is the vertex
  MediumSample flight;  // kMedium: σ_s and the phase parameters there
  Vec3 d;               // the unit direction the path arrived along
  // kMedium: whether the vertex lies on the ray's first piece (no null
  // boundary crossed), and that piece's length (infinity: nothing ahead).
  bool first_piece = false;
  float piece_length = 0;
};

// Follows `ray` from its origin in `*medium`: a free flight through each
// medium (its weight multiplies *beta), null boundaries crossed (updating
// *ray and *medium), up to the next surface with a BSDF or medium vertex.
// kEnd: no throughput left, a boundary met from the wrong side (counted in
// medium_inconsistencies), or a runaway loop of crossings.
MediumStep AdvanceThroughMedia(const Scene& scene, Ray* ray, int* medium, Color* beta,
                               Sampler& sampler, RenderCounters* counters);

// Transmittance along `ray` (unit direction, from its origin; tmin only
// skips intersections) toward `target`, starting in `medium`: 0 when a
// surface with a BSDF is in the way, else the product of the media's
// estimates over the pieces between null boundaries. `to_infinity`: the
// light is at infinity in the direction of `target`, so the last piece
// does not end there.
Color TransmittanceAlong(const Scene& scene, Ray ray, const Vec3& target, int medium,
                         bool to_infinity, Sampler& sampler, RenderCounters* counters);

// τ_w of the bidirectional weights (MEDIA.md §4) for the segment from `a`
// to `b` (or from `a` along the unit `b` to infinity), starting in
// `medium`: Y of the exact transmittance of its homogeneous pieces, grid
// pieces counting 1, surfaces ignored (visibility is the contribution's).
// A deterministic function of its arguments alone: the technique that
// joins a VPS at a to a VPL at b and the eye path that stores the segment
// for the VPS at b call it alike and agree to the bit.
float WeightTransmittanceBetween(const Scene& scene, const Vec3& a, const Vec3& b, int medium,
                                 bool to_infinity);

}  // namespace bdlc
