// The factors of one VPS–VPL pair (ALGORITHM.md eq. 3): material M at the
// sensor point, transit T, directionality D and intensity I of the VPL.
#pragma once

#include <algorithm>

#include "renderer/scene/scene.h"
#include "renderer/vpl/vpl.h"

namespace bdlc {

// A virtual point sensor: a shading point on an eye path. For standard VPL
// rendering it is the first non-delta hit of an eye ray.
struct Vps {
  SurfaceHit hit;
  Vec3 wo;       // local direction toward the previous eye vertex
  Color S;       // strength: eye throughput × α_M, divided by the eye paths per pixel
  float alpha_m; // normalisation of M (an albedo)
};

struct PairTerms {
  Color M;        // f_x(wo, ψ) |cos| / α_M
  float T = 0;    // 1/d² (1 for VPLs at infinity), visibility not included
  Color D;        // the VPL's directionality toward x
  Ray shadow;     // segment to test for visibility (set for valid pairs only)
  bool valid = false;  // false: the pair contributes nothing (back-facing, ...)
};

// Factors of the pair without visibility. Never NaN: coincident points
// give valid = false, and d² is floored relative to the scene's size only
// through clamping, by the caller.
PairTerms EvaluatePair(const Scene& scene, const Vps& vps, const Vpl& vpl);

// The weight of standard VPL rendering, eq. 4 of Walter et al. 2012 with
// w^E = w^μ = 1: min(w^C, w^D). w^D applies to scattering VPLs only: no
// later technique takes what it removes, and on an emitter it would remove
// direct light for good (ALGORITHM.md §4, our choice).
inline float StandardVplWeight(const PairTerms& t, const Vpl& vpl, float c_clamp, float c_d) {
  float w = 1;
  float mtd = (t.M * t.D).Max() * t.T, d = t.D.Max();
  if (mtd > 0) w = std::min(w, c_clamp / mtd);
  if (d > 0 && vpl.kind == VplKind::kSurface) w = std::min(w, c_d / d);
  return w;
}

// D of a VPL toward unit direction `w` (from the VPL outward).
Color VplDirectionality(const Scene& scene, const Vpl& vpl, const Vec3& w);

// Upper bound of min(D, c_d) of a surface VPL over the directions of a
// world-space cone (outward), from its BSDF's cone bound. c_d where the cone
// reaches the shading horizon (the adjoint correction is unbounded there).
float MaxVplDirectionalityOverCone(const Scene& scene, const Vpl& vpl, const Cone& world,
                                   float c_d);

}  // namespace bdlc
