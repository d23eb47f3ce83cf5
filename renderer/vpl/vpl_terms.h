// The factors of one VPS–VPL pair (ALGORITHM.md eq. 3): material M at the
// sensor point, transit T, directionality D and intensity I of the VPL.
#pragma once

#include <algorithm>

#include "renderer/core/render_counters.h"
#include "renderer/scene/scene.h"
#include "renderer/subsurface/subsurface_material.h"
#include "renderer/vpl/bidir_weights.h"
#include "renderer/vpl/vpl.h"

namespace bdlc {

// A virtual point sensor: a shading point on an eye path. For standard VPL
// rendering it is the first non-delta hit of an eye ray; bidirectional
// lightcuts makes one at every non-delta vertex of a longer eye path.
struct Vps {
  SurfaceHit hit;  // in a medium: hit.p only
  Vec3 wo;       // local direction toward the previous eye vertex (in a medium: unused)
  Color S;       // strength: eye throughput × α_M, divided by the eye paths per pixel
  float alpha_m; // normalisation of M (an albedo)
  VpsWeightState weights;  // what its weights need of the eye path (first VPS: the default)
  // ω_j in world space, unit, as the technique before takes it (the eye
  // path's StateAfterBounce); needed by later VPSs and in media.
  Vec3 wo_world;
  int medium = -1;     // the medium the eye path arrived in (in a medium: its own)
  // In a medium: its phase function and the function's parameters there.
  const PhaseFunction* phase_fn = nullptr;
  PhaseContext phase{};
  // An eye path's first vertex on the camera ray's first medium piece,
  // which the equiangular technique samples too (equiangular_technique.h):
  // the piece's origin and length, the vertex's distance along it (−1:
  // not such a vertex). The ray's direction is −wo_world.
  Vec3 segment_origin{};
  float segment_length = 0, segment_t = -1;
  // Where an eye path left a subsurface material (its BSDF the exit's): as
  // a light vertex, light enters here, so its D toward the entry is the
  // entry VPL's, whose largest channel is 1.
  bool subsurface_exit = false;

  bool InMedium() const { return phase_fn != nullptr; }
};

// The BSDF a surface VPL scatters with: its shape's, or at a subsurface
// material's exit the exit's (the boundary itself makes no surface VPL).
inline const Bsdf& VplBsdf(const Scene& scene, const Vpl& vpl) {
  const Bsdf* b = scene.shapes()[vpl.index].bsdf.get();
  if (const SubsurfaceMaterial* m = AsSubsurface(b)) [[unlikely]] return m->exit();
  return *b;
}

struct PairTerms {
  Color M;        // f_x(wo, ψ) |cos| / α_M; in a medium f_p(wo, ψ)
  float T = 0;    // 1/d² (1 for VPLs at infinity), visibility and media not included
  Vec3 psi;       // unit direction from the VPS toward the VPL (world)
  Color D;        // the VPL's directionality toward x
  // Segment to test for visibility (set for valid pairs only). In a scene
  // with media: the ray toward `target`, starting in `medium`, for
  // TransmittanceAlong; and τ_w, the weights' transmittance
  // (WeightTransmittanceBetween), so that they take T τ_w.
  Ray shadow;
  Vec3 target;
  int medium = -1;
  float tau_w = 1;
  bool valid = false;  // false: the pair contributes nothing (back-facing, ...)
  // A subsurface segment (a VPS at an entry, a kSubsurfaceEntry VPL on its
  // shape): no visibility, T = max_c π g_c(d), D = π g(d) / T.
  bool subsurface = false;
};

// Light arriving within this cosine of a VPS's geometric horizon is left
// out: it carries ~1e-6 of the cosine-weighted light, and without it the D
// of a Lambertian eye vertex is bounded even with a shading normal
// (|ψ·n_s| / |ψ·n_g| ≤ 1 + sin δ / this), which pruning needs
// (MaxDirectionalityOverLight).
inline constexpr float kMinLightCosine = 1e-3f;

// The medium a segment from the VPS along ψ starts in.
inline int MediumToward(const Scene& scene, const Vps& x, const Vec3& psi) {
  if (x.InMedium()) return x.medium;
  const Shape& s = scene.shapes()[x.hit.shape];
  return s.IsMediumTransition() ? s.MediumToward(psi, x.hit.ng) : x.medium;
}

// The VPS's M_j toward unit ψ (world).
Color VpsMaterial(const Scene& scene, const Vps& vps, const Vec3& psi);

// Factors of the pair without visibility. Never NaN: coincident points
// give valid = false, and d² is floored relative to the scene's size only
// through clamping, by the caller.
PairTerms EvaluatePair(const Scene& scene, const Vps& vps, const Vpl& vpl);

// What the valid pair's segment lets through: visibility, 0 or 1; in a
// scene with media an unbiased estimate of its transmittance in [0, 1]
// (TransmittanceAlong), its random numbers seeded by the pair's two ends,
// so that the same pair gives the same value in any process.
Color PairTransmittance(const Scene& scene, const Vps& vps, const Vpl& vpl, const PairTerms& t,
                        RenderCounters* counters);

// The one RGB → scalar rule of the weights, for M and for D alike: the
// largest channel. The cluster bounds bound the largest channel too, so a
// weighted term of any channel stays below its pair's bound.
inline double WeightScalar(const Color& c) { return c.Max(); }

// Which constraints the VPL's pairs take (VplRole): a scattering vertex,
// a sample of an area or environment light, or a delta light itself.
inline VplRole RoleOf(const Scene& scene, const Vpl& vpl) {
  switch (vpl.kind) {
    case VplKind::kSurface:
    case VplKind::kMedium:
    case VplKind::kSubsurfaceEntry: return VplRole::kScattering;
    case VplKind::kIsotropic:
    case VplKind::kSpot: return VplRole::kDeltaEmitter;  // point and spot lights only
    case VplKind::kCosine: return VplRole::kEmitter;
    case VplKind::kInfinite: break;
  }
  return scene.lights()[vpl.index]->IsDelta() ? VplRole::kDeltaEmitter : VplRole::kEmitter;
}

// The weight of the pair (eq. 4 through the VPS's own technique, §4b): for
// a VPS that starts its eye path it is standard VPL's min(w^C, w^D, 1); a
// later VPS recomputes its predecessor's weight from its own D toward the
// light. w^D applies to scattering VPLs only: no later technique takes what
// it removes, and on an emitter it would remove direct light for good
// (ALGORITHM.md §4, our choice). A first VPS that the equiangular
// technique samples too takes its share of a point light's pair
// (EquiangularFlightShare).
double PairWeight(const Scene& scene, const Vps& vps, const Vpl& vpl, const PairTerms& t,
                  const WeightSettings& s);
// Both weights the pair's technique computes: w_{j−1} (recomputed) and w_j.
PairWeights PairTechniqueWeights(const Scene& scene, const Vps& vps, const Vpl& vpl,
                                 const PairTerms& t, const WeightSettings& s);

// D of a surface vertex (ALGORITHM.md eq. 18): light arriving from `wi`
// leaves toward `w` (unit, world), with the adjoint shading-normal
// correction of Veach (eq. 5.19); `alpha_d` its normalisation. One function
// for VPLs and for a VPS's own D, so both techniques weigh a path alike.
Color SurfaceDirectionality(const Bsdf& bsdf, const Frame& frame, const Vec3& ng, TexCoord tc,
                            const Vec3& wi, const Vec3& w, float alpha_d);
// α_D of a surface vertex lit from `wi_local` (shading frame).
inline float DirectionalityNorm(const Bsdf& bsdf, const Vec3& wi_local, TexCoord tc) {
  return bsdf.Albedo(wi_local, BsdfContext{tc.uv, Transport::kImportance, tc.width}).Max();
}

// D of eye vertex `x` lit from `wi` toward `w` (unit, world) exactly as a
// VPL stored at x computes it: its normals and `wi` rounded to PackedUnit,
// α_D from the unrounded ones (as the VPL pass takes it). A VPS recomputing
// its predecessor's weight and the light path's own technique then agree
// to float rounding, not to the 1e-4 rad of PackedUnit, which moves a sharp
// lobe's D by tenths of a percent.
Color EyeVertexDirectionality(const SurfaceHit& x, const Vec3& wi, const Vec3& w);
// The same for any VPS, in a medium too.
Color VpsDirectionality(const Scene& scene, const Vps& x, const Vec3& wi, const Vec3& w);

// The VPL a light path stores at a medium vertex that light reached from
// `wi` (unit, world): one function for the VPL pass and for an eye
// vertex's own D, which both round its directions alike.
Vpl MediumVpl(const Vec3& p, const Vec3& wi, int medium, const PhaseContext& ctx, const Color& I);

// D of a VPL toward unit direction `w` (from the VPL outward).
Color VplDirectionality(const Scene& scene, const Vpl& vpl, const Vec3& w);

// Upper bound of min(D, c_d) of a surface VPL over the directions of a
// world-space cone (outward), from its BSDF's cone bound. c_d where the cone
// reaches the shading horizon (the adjoint correction is unbounded there).
// Made once per VPL: a light tree evaluates it over a hundred or so cube-map
// cells, and decoding the VPL's four packed directions each time was most
// of the cost of building a glossy scene's tree.
class VplDirectionalityBound {
 public:
  VplDirectionalityBound(const Scene& scene, const Vpl& vpl);
  float MaxOverCone(const Cone& world, float c_d) const;

 private:
  Frame frame_;         // shading frame
  Vec3 ng_;             // geometric normal
  Vec3 wi_;             // shading frame: toward where the light came from (in a medium: world)
  const Bsdf* bsdf_ = nullptr;
  const PhaseFunction* phase_ = nullptr;  // a medium VPL's
  PhaseContext phase_ctx_;
  TexCoord tc_;
  float scale_;         // |wi.z| / (|wi · ng| α_D)
};

}  // namespace bdlc
