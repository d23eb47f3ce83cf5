// The light interface.
//
// Three kinds: area lights (emitting shapes, hit by rays), delta lights
// (point, spot, directional; never hit) and infinite lights (constant,
// environment map; seen by rays that escape the scene).
// Units: area and infinite lights give radiance [W/(m² sr)], point and spot
// lights intensity [W/sr], directional lights irradiance [W/m²].
#pragma once

#include <cstdint>

#include "renderer/core/vec.h"
#include "renderer/geometry/surface_hit.h"

namespace bdlc {

// How a VPL placed on a light itself spreads its intensity over directions:
// D = pattern(ω) / α, α the pattern's integral over the sphere, so that D
// integrates to 1 (the directionality of Walter et al. 2012, eq. 18) and
// the VPL's intensity is the flux its path carries — the same units for
// every light, so that VPL intensities are nearly equal and C_clamp, which
// divides by their average, means the same in every scene.
enum class EmitterPattern : uint8_t {
  kCosine,     // diffuse area emitter: pattern max(0, cos θ) about the normal, α = π
  kIsotropic,  // point light: pattern 1, α = 4π
  kSpot,       // spot light: pattern falloff(θ) about the axis, α = ∫ falloff dω
  kInfinite,   // directional or environment light: a VPL at infinity, no distance
               // term; pattern 1 along its one direction, α = the area of the disk
               // its paths enter through, so that D · I is the irradiance it delivers
};

// The start of a light path (pass 1 of VPL rendering).
struct EmissionSample {
  Vec3 p;          // origin of the path (infinite lights: on a disk beyond the scene)
  Vec3 p_error;    // error bound of p, for spawning the first ray
  Vec3 n;          // surface normal (area), emission axis (spot), direction toward the light (infinite)
  Vec3 d;          // direction of travel of the first segment, unit
  // Flux carried by the path: Le cos / (pdf_pos pdf_dir), before dividing by
  // the light-selection probability and the number of paths.
  Color weight;
  // The VPL at the light itself: its intensity (the flux of the path, but
  // for the spot's falloff, which D carries) and α, the normalisation of its
  // directionality D = pattern / α (see EmitterPattern).
  Color vpl_intensity;
  float vpl_alpha_d = 1;
  EmitterPattern pattern = EmitterPattern::kCosine;
  bool valid = false;
};

// The densities with which SampleLe starts a path: `pos` of its origin
// [1/m²] (on the emitter; for lights at infinity, on their entry disk; 1
// for a point), `dir` of its direction [1/sr] (1 for a directional light's
// one direction). Bidirectional path tracing weighs its strategies by them.
struct EmissionPdf {
  float pos = 0, dir = 0;
};

struct LightSample {
  Color radiance;                // arriving at ref from the light (not divided by pdf)
  Vec3 wi;                       // unit direction from ref toward the light
  Vec3 p;                        // point on the light (undefined for infinite/directional)
  Vec3 n;                        // area lights: the emitter's normal at p
  float distance = kInfinity;    // from ref to p
  float pdf = 0;                 // solid-angle density at ref; 1 for delta lights
  bool delta = false;
};

class Light {
 public:
  enum class Kind { kArea, kDelta, kInfinite };
  explicit Light(Kind kind) : kind_(kind) {}
  virtual ~Light() = default;

  Kind kind() const { return kind_; }
  bool IsDelta() const { return kind_ == Kind::kDelta; }
  bool IsInfinite() const { return kind_ == Kind::kInfinite; }
  // Paths from it start on a disk beyond the scene and no distance term
  // applies: infinite lights and the directional light.
  virtual bool AtInfinity() const { return IsInfinite(); }

  // Called once the scene's bounds are known (infinite and directional
  // lights need the bounding sphere).
  virtual void Prepare(const Vec3& scene_center, float scene_radius) {}

  // Samples a point/direction on the light as seen from `ref`. pdf = 0 means
  // no sample (e.g. ref behind a one-sided emitter).
  virtual LightSample SampleLi(const Vec3& ref, Vec2 u) const = 0;

  // Area lights: radiance leaving the light at `hit` toward `w` (unit).
  virtual Color Emitted(const SurfaceHit& hit, const Vec3& w) const { return {}; }
  // Area lights: solid-angle density at `ref` of SampleLi choosing `hit`.
  virtual float PdfLi(const Vec3& ref, const SurfaceHit& hit) const { return 0; }

  // Infinite lights: radiance arriving along a ray with direction -d, i.e.
  // seen when looking toward d; and the density of SampleLi choosing d.
  virtual Color Background(const Vec3& d) const { return {}; }
  virtual float PdfBackground(const Vec3& d) const { return 0; }
  // Infinite lights: α of their VPLs' directionality D = 1 / α, the area of
  // the disk their paths enter through (EmissionSample::vpl_alpha_d).
  virtual float InfiniteVplAlpha() const { return 0; }

  // Total emitted power (for choosing lights in proportion to it).
  virtual Color Power() const = 0;

  // Samples where a light path starts and where it goes (pass 1 of VPL
  // rendering). `u_pos` picks the point (or, for infinite lights, the
  // direction), `u_dir` the direction (or the point on the entry disk).
  virtual EmissionSample SampleLe(Vec2 u_pos, Vec2 u_dir) const = 0;
  // SampleLe's densities for a path leaving along `d` from a point with
  // normal `n` (area lights; ignored by the others).
  virtual EmissionPdf PdfLe(const Vec3& n, const Vec3& d) const = 0;

 private:
  Kind kind_;
};

}  // namespace bdlc
