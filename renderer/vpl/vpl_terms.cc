#include "renderer/vpl/vpl_terms.h"

#include <bit>
#include <cmath>

#include "renderer/core/rng.h"
#include "renderer/lights/delta_lights.h"
#include "renderer/materials/bsdf.h"
#include "renderer/scene/medium_transport.h"
#include "renderer/vpl/equiangular_technique.h"

namespace bdlc {

Color VplDirectionality(const Scene& scene, const Vpl& v, const Vec3& w) {
  switch (v.kind) {
    case VplKind::kCosine:
      return Color(std::max(0.f, Dot(v.n, w)) / v.alpha_d);
    case VplKind::kIsotropic:
      return Color(1 / v.alpha_d);
    case VplKind::kSpot: {
      const auto* spot = static_cast<const SpotLight*>(scene.lights()[v.index].get());
      return Color(spot->Falloff(spot->frame().ToLocal(w)) / v.alpha_d);
    }
    case VplKind::kInfinite:
      return Color(1 / v.alpha_d);
    case VplKind::kMedium:
      return Color(scene.medium(int(v.index))->phase().Eval(v.wi, w, StoredPhaseContext(v)));
    case VplKind::kSubsurfaceEntry:
      return {};  // no ordinary segment leaves it
    case VplKind::kSurface:
      break;
  }
  Vec3 n = v.n, s = v.s, ng = v.ng;
  return SurfaceDirectionality(VplBsdf(scene, v), Frame(s, Cross(n, s), n), ng,
                               {v.uv, v.uv_width}, v.wi, w, v.alpha_d);
}

Color SurfaceDirectionality(const Bsdf& bsdf, const Frame& f, const Vec3& ng, TexCoord tc,
                            const Vec3& wi_world, const Vec3& w, float alpha_d) {
  Vec3 wi = f.ToLocal(wi_world), wo = f.ToLocal(w);
  float cos_g = Dot(w, ng);
  if (cos_g * wo.z <= 0 || !(alpha_d > 0)) return {};
  // Importance transport: light arrives from wi and leaves toward w. With
  // the adjoint shading-normal correction of Veach (eq. 5.19).
  Color f_cos = bsdf.Eval(wi, wo, BsdfContext{tc.uv, Transport::kImportance, tc.width});
  if (f_cos.IsBlack()) return {};
  float correction = std::abs(wi.z * cos_g) / std::abs(Dot(wi_world, ng) * wo.z);
  return f_cos * (correction / alpha_d);
}

Color EyeVertexDirectionality(const SurfaceHit& x, const Vec3& wi, const Vec3& w) {
  float alpha_d = DirectionalityNorm(*x.bsdf, x.frame.ToLocal(wi), {x.uv, x.uv_width});
  Vec3 n = PackedUnit(x.frame.n), s = PackedUnit(x.frame.s), ng = PackedUnit(x.ng);
  return SurfaceDirectionality(*x.bsdf, Frame(s, Cross(n, s), n), ng, {x.uv, x.uv_width},
                               PackedUnit(wi), w, alpha_d);
}

Vpl MediumVpl(const Vec3& p, const Vec3& wi, int medium, const PhaseContext& ctx, const Color& I) {
  Vpl v;
  v.kind = VplKind::kMedium;
  v.p = p;
  v.wi = wi;
  v.I = I;
  v.index = uint32_t(medium);
  StorePhaseContext(ctx, &v);
  return v;
}

Color VpsDirectionality(const Scene& scene, const Vps& x, const Vec3& wi, const Vec3& w) {
  if (!x.InMedium()) {
    if (x.subsurface_exit) [[unlikely]] return Color(1.f);
    // Where the eye path enters, light leaves (it entered elsewhere): D by
    // the exit's BSDF, as the VPL pass stores an exit (its wi the normal).
    if (const SubsurfaceMaterial* m = AsSubsurface(x.hit.bsdf)) [[unlikely]] {
      SurfaceHit exit = x.hit;
      exit.bsdf = &m->exit();
      return EyeVertexDirectionality(exit, exit.frame.n, w);
    }
    return EyeVertexDirectionality(x.hit, wi, w);
  }
  return VplDirectionality(scene, MediumVpl(x.hit.p, wi, x.medium, x.phase, Color()), w);
}

Color VpsMaterial(const Scene& scene, const Vps& vps, const Vec3& psi) {
  if (vps.InMedium()) return Color(vps.phase_fn->Eval(vps.wo_world, psi, vps.phase));
  const SurfaceHit& x = vps.hit;
  return x.bsdf->Eval(vps.wo, x.frame.ToLocal(psi), BsdfContext{x.uv, Transport::kRadiance, x.uv_width}) /
         vps.alpha_m;
}

Color PairTransmittance(const Scene& scene, const Vps& vps, const Vpl& vpl, const PairTerms& t,
                        RenderCounters* counters) {
  if (t.subsurface) return Color(1.f);  // under the surface: nothing stops it
  if (!scene.has_media()) {
    ++counters->shadow_rays;
    return Color(scene.Occluded(t.shadow) ? 0.f : 1.f);
  }
  uint64_t key = 0;
  for (float f : {vps.hit.p.x, vps.hit.p.y, vps.hit.p.z, vpl.p.x, vpl.p.y, vpl.p.z})
    key = HashCombine(key, std::bit_cast<uint32_t>(f));
  Sampler sampler(key, kPairTransmittanceDomain, vpl.wi.bits(), uint64_t(vpl.kind));
  return TransmittanceAlong(scene, t.shadow, t.target, t.medium, vpl.kind == VplKind::kInfinite,
                            sampler, counters);
}

double PairWeight(const Scene& scene, const Vps& vps, const Vpl& vpl, const PairTerms& t,
                  const WeightSettings& s) {
  double w = PairTechniqueWeights(scene, vps, vpl, t, s).w;
  if (vps.segment_t >= 0) w *= EquiangularFlightShare(scene, vps, vpl);
  return w;
}

PairWeights PairTechniqueWeights(const Scene& scene, const Vps& vps, const Vpl& vpl,
                                 const PairTerms& t, const WeightSettings& s) {
  const VpsWeightState& v = vps.weights;
  // D_j of the VPS toward its predecessor, lit from the VPL: for the
  // earlier technique's weight and for F_j (while Γ_j = ∞, F_j = 1).
  double d = 0;
  if ((!v.first && !v.prev_delta) || !std::isinf(v.gamma))
    d = WeightScalar(VpsDirectionality(scene, vps, t.psi, vps.wo_world));
  return WeighPair(v, WeightScalar(t.M), d, WeightScalar(t.D), t.T * t.tau_w, RoleOf(scene, vpl),
                   false, s);
}

VplDirectionalityBound::VplDirectionalityBound(const Scene& scene, const Vpl& v) {
  if (v.kind == VplKind::kMedium) {
    phase_ = &scene.medium(int(v.index))->phase();
    phase_ctx_ = StoredPhaseContext(v);
    wi_ = v.wi;
    return;
  }
  bsdf_ = &VplBsdf(scene, v);
  tc_ = {v.uv, v.uv_width};
  Vec3 n = v.n, s = v.s, wi_world = v.wi;
  ng_ = v.ng;
  frame_ = Frame(s, Cross(n, s), n);
  wi_ = frame_.ToLocal(wi_world);
  scale_ = std::abs(wi_.z) / (std::abs(Dot(wi_world, ng_)) * v.alpha_d);
}

float VplDirectionalityBound::MaxOverCone(const Cone& world, float c_d) const {
  if (phase_) return std::min(c_d, phase_->MaxEvalOverCone(wi_, world, phase_ctx_) * 1.0001f);
  // D = f(wi, ω) |cos_s(ω)| · |cos_g(ω)| / |cos_s(ω)| · |wi.z| / (|wi·ng| α): the BSDF
  // bound (cosine included) times the largest |cos_g| / |cos_s| over the cone.
  float g_lo, g_hi, s_lo, s_hi;
  CosRangeTo(world, ng_, &g_lo, &g_hi);
  CosRangeTo(world, frame_.n, &s_lo, &s_hi);
  if (s_lo <= 0 && s_hi >= 0) return c_d;  // the cone meets the shading horizon
  float max_cos_g = std::max(std::abs(g_lo), std::abs(g_hi));
  float min_cos_s = std::min(std::abs(s_lo), std::abs(s_hi));
  float e = bsdf_->MaxEvalOverCone(wi_, world.WithAxis(frame_.ToLocal(world.axis)),
                                   BsdfContext{tc_.uv, Transport::kImportance, tc_.width});
  float bound = e * (max_cos_g / min_cos_s) * scale_;
  return std::min(c_d, bound * 1.0001f);  // NaN (0 · ∞) gives c_d too
}

namespace {

// A subsurface segment from a VPS at an entry to a VPL where light entered
// the same shape: s(x, ωo) τ s(y, ωi) with s(y) in I, ALGORITHM.md §6.
// Out of line and apart from the hot code (cold), filling the caller's
// terms: the ordinary pairs' path keeps its one return object, and a scene
// without subsurface materials its instruction-cache layout.
[[gnu::cold]] [[gnu::noinline]] void SubsurfacePair(const Vps& vps, const Vpl& vpl, PairTerms* t) {
  const SurfaceHit& x = vps.hit;
  const SubsurfaceMaterial* m = vps.InMedium() ? nullptr : AsSubsurface(x.bsdf);
  if (!m || x.shape != vpl.index) return;
  Vec3 d = vpl.p - x.p;
  float r = Length(d);
  if (!(r > 0)) return;
  Color tau = m->Transit(r);
  float tau_max = tau.Max();
  if (!(tau_max > 0) || !std::isfinite(tau_max)) return;
  t->psi = d / r;
  t->T = tau_max;
  t->D = tau / tau_max;
  t->M = m->EndWeight(vps.wo.z, BsdfContext{x.uv, Transport::kRadiance, x.uv_width}) * (kInvPi / vps.alpha_m);
  if (t->M.IsBlack()) return;
  t->subsurface = true;
  t->valid = true;
}

}  // namespace

PairTerms EvaluatePair(const Scene& scene, const Vps& vps, const Vpl& vpl) {
  PairTerms t;
  if (vpl.kind == VplKind::kSubsurfaceEntry) [[unlikely]] {
    SubsurfacePair(vps, vpl, &t);
    return t;
  }
  const SurfaceHit& x = vps.hit;
  bool infinite = vpl.kind == VplKind::kInfinite;
  Vec3 psi;
  if (infinite) {
    psi = vpl.n;
    t.T = 1;
  } else {
    Vec3 d = vpl.p - x.p;
    float d2 = LengthSquared(d);
    if (!(d2 > 0)) return t;
    psi = d / std::sqrt(d2);
    t.T = 1 / d2;
    if (!std::isfinite(t.T)) return t;
  }
  t.psi = psi;
  // The factors first: the shadow segment only for pairs that carry light.
  if (vps.InMedium()) {
    t.M = VpsMaterial(scene, vps, psi);
  } else {
    Vec3 psi_local = x.frame.ToLocal(psi);
    float cos_g = Dot(psi, x.ng);
    if (cos_g * psi_local.z <= 0 || std::abs(cos_g) < kMinLightCosine) return t;
    t.M = x.bsdf->Eval(vps.wo, psi_local, BsdfContext{x.uv, Transport::kRadiance, x.uv_width}) / vps.alpha_m;
  }
  if (t.M.IsBlack()) return t;
  t.D = VplDirectionality(scene, vpl, -psi);
  if (t.D.IsBlack()) return t;
  // Push a surface VPL's end off its surface toward x so the segment stops short of it.
  Vec3 end = vpl.p;
  if (!infinite && (vpl.kind == VplKind::kSurface || vpl.kind == VplKind::kCosine)) {
    float e = 64 * 0x1p-24f * std::max(std::abs(vpl.p.x), std::max(std::abs(vpl.p.y), std::abs(vpl.p.z)));
    end = OffsetRayOrigin(vpl.p, Vec3(e), vpl.ng, -psi);
  }
  if (!scene.has_media()) {
    t.shadow = infinite ? x.SpawnRay(psi) : x.SpawnRayTo(end);
  } else {
    // Through media the segment starts on the surface (MediumRay) or at the
    // medium vertex itself; τ_w from the two points, as the eye path takes it.
    t.shadow = vps.InMedium() ? Ray{x.p, psi} : MediumRay(x, psi);
    t.medium = MediumToward(scene, vps, psi);
    t.target = end;
    t.tau_w = WeightTransmittanceBetween(scene, x.p, infinite ? psi : vpl.p, t.medium, infinite);
  }
  t.valid = true;
  return t;
}

}  // namespace bdlc
