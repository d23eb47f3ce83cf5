// Virtual point lights: the vertices of light paths (pass 1 of VPL and
// bidirectional lightcuts rendering, Walter et al. 2012 §1).
//
// A VPL is plain data — indices, no pointers — so a set of them can be
// serialised and broadcast as one blob. Its contribution to a shading point
// x is   M(ψ) · T · D(−ψ) · I   (ALGORITHM.md eq. 3), with ψ the direction
// from x to the VPL, T = V/d² (V alone for VPLs at infinity; through media
// the transmittance τ in place of V, no cosines: MEDIA.md §4), D the VPL's
// directionality normalised to integrate to about 1, I its intensity.
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

#include "renderer/core/packed_unit.h"
#include "renderer/core/vec.h"
#include "renderer/media/phase_function.h"

namespace bdlc {

enum class VplKind : uint8_t {
  kSurface,    // scattering vertex: D from its BSDF and the direction light came from
  kCosine,     // on a diffuse area emitter: D = max(0, cos θ) / α (α = π)
  kIsotropic,  // point light: D = 1 / α (α = 4π)
  kSpot,       // spot light `index`: D = falloff / α (α = ∫ falloff dω)
  kInfinite,   // directional or environment light: direction `n`, no distance term,
               // D = 1 / α (α: the area its paths enter through; D · I = irradiance)
  kMedium,     // scattering vertex in medium `index`: D = f_p(wi → ω), which integrates
               // to 1 (α_D = σ_s is in I, MEDIA.md §4); no normal, no texture
  kSubsurfaceEntry,  // where light entered subsurface shape `index` (ALGORITHM.md §6):
                     // its pairs are subsurface segments to sensor points on that
                     // shape, T = π g(d), D = 1; I holds s(y, wi) / |cos| = √A F_t / (π √c)
                     // times the light path's flux; n, ng: its normals; no other pairs
};

// Whether the VPL is a vertex on a light (the others scatter).
inline bool OnLight(VplKind k) {
  return k != VplKind::kSurface && k != VplKind::kMedium && k != VplKind::kSubsurfaceEntry;
}

struct Vpl {
  Vec3 p;          // position (unused for kInfinite)
  PackedUnit n;    // shading normal (kSurface), emitter normal (kCosine), spot axis, or
                   // unit direction toward the light (kInfinite)
  PackedUnit ng;   // geometric normal (kSurface, kCosine)
  PackedUnit s;    // shading tangent (kSurface): the frame is (s, n × s, n)
  PackedUnit wi;   // kSurface: unit direction toward where the light came from
  Color I;       // intensity
  Vec2 uv;       // kSurface: texture coordinates
  float uv_width = 0;  // kSurface: the texture footprint there (SurfaceHit::uv_width)
  uint32_t index = 0;  // kSurface: shape (for its BSDF); on a light: the light
  float alpha_d = 1;   // the normalisation of D: an albedo (kSurface), the
                       // emitter pattern's integral (see EmitterPattern)
  VplKind kind = VplKind::kSurface;
};

// A kMedium VPL has no frame, texture coordinates or α_D: its phase
// parameters live in those fields, so a medium costs no byte per VPL. The
// fiber axis is `n`; an SGGX matrix's six floats are the bits of uv,
// uv_width, ng, s and alpha_d (a medium has one kind of parameter or none).
inline void StorePhaseContext(const PhaseContext& c, Vpl* v) {
  v->n = c.fiber;
  v->uv = Vec2(c.sggx[0], c.sggx[1]);
  v->uv_width = c.sggx[2];
  v->ng = PackedUnit::FromBits(std::bit_cast<uint32_t>(c.sggx[3]));
  v->s = PackedUnit::FromBits(std::bit_cast<uint32_t>(c.sggx[4]));
  v->alpha_d = c.sggx[5];
}
inline PhaseContext StoredPhaseContext(const Vpl& v) {
  PhaseContext c;
  c.fiber = v.n;
  c.sggx[0] = v.uv.x, c.sggx[1] = v.uv.y, c.sggx[2] = v.uv_width;
  c.sggx[3] = std::bit_cast<float>(v.ng.bits());
  c.sggx[4] = std::bit_cast<float>(v.s.bits());
  c.sggx[5] = v.alpha_d;
  return c;
}

struct VplSet {
  std::vector<Vpl> vpls;
  uint64_t paths = 0;     // light paths traced (intensities are divided by it)
  // Light-path vertices made; more than the VPLs stored, which keep one VPL
  // for all the coincident ones on a point, spot or directional light.
  uint64_t vertices = 0;
  double i_avg = 0;       // mean luminance of the intensities (for C_clamp)
  double seconds = 0;     // time of the pass
  // Importance-based acceptance (vpl_acceptance.h): whether it ran, and the
  // fraction of candidate VPLs it kept.
  bool importance = false;
  double acceptance = 1;
  // Light paths ended by a medium boundary met from the wrong side (the
  // scene's interior/exterior declarations disagree); 0 in a sound scene.
  uint64_t medium_inconsistencies = 0;
  size_t bytes() const { return vpls.size() * sizeof(Vpl); }
};

}  // namespace bdlc
