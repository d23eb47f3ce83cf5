#include "renderer/materials/conductor.h"

#include "renderer/materials/fresnel.h"

namespace bdlc {

Conductor::Conductor(ConductorIor ior, TextureRef specular_reflectance)
    : DeltaBsdf(kDeltaReflection), ior_(ior), ks_(std::move(specular_reflectance)) {}

std::optional<BsdfSample> Conductor::Sample(const Vec3& wo, float, Vec2,
                                            const BsdfContext& ctx) const {
  if (wo.z <= 0) return std::nullopt;
  return BsdfSample{Vec3(-wo.x, -wo.y, wo.z), Albedo(wo, ctx), 1.f, true};
}

Color Conductor::Albedo(const Vec3& wo, const BsdfContext& ctx) const {
  if (!(wo.z > 0)) return {};
  Color f = ior_.perfect_mirror ? Color(1.f) : FresnelConductor(wo.z, ior_.eta, ior_.k);
  return f * ks_->Eval(ctx.tex());
}

RoughConductor::RoughConductor(Roughness distribution, ConductorIor ior,
                               TextureRef specular_reflectance)
    : Bsdf(kGlossyReflection), rough_(std::move(distribution)), ior_(ior), ks_(std::move(specular_reflectance)) {}

Color RoughConductor::Fresnel(float cos_i) const {
  return ior_.perfect_mirror ? Color(1.f) : FresnelConductor(cos_i, ior_.eta, ior_.k);
}

Color RoughConductor::Eval(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const {
  const Microfacet mf = rough_.At(ctx);
  if (wo.z <= 0 || wi.z <= 0) return {};
  Vec3 m = Normalize(wo + wi);
  float d = mf.D(m);
  if (d == 0) return {};
  float g = mf.G(wo, wi, m);
  // cosθi cancels against the cosine factor of Eval's contract.
  return Fresnel(Dot(wi, m)) * ks_->Eval(ctx.tex()) * (d * g / (4 * wo.z));
}

float RoughConductor::Pdf(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const {
  const Microfacet mf = rough_.At(ctx);
  if (wo.z <= 0 || wi.z <= 0) return 0;
  Vec3 m = Normalize(wo + wi);
  float dot = Dot(wo, m);
  if (!(dot > 0)) return 0;
  return mf.Pdf(wo, m) / (4 * dot);
}

std::optional<BsdfSample> RoughConductor::Sample(const Vec3& wo, float, Vec2 u,
                                                 const BsdfContext& ctx) const {
  const Microfacet mf = rough_.At(ctx);
  if (wo.z <= 0) return std::nullopt;
  Vec3 m = mf.Sample(wo, u);
  Vec3 wi = Reflect(wo, m);
  if (wi.z <= 0) return std::nullopt;
  return SampleFor(wo, wi, ctx);
}

Color RoughConductor::Albedo(const Vec3& wo, const BsdfContext& ctx) const {
  return wo.z > 0 ? Fresnel(wo.z) * ks_->Eval(ctx.tex()) : Color();
}

}  // namespace bdlc

#include "renderer/materials/cone_bound.h"

namespace bdlc {

float RoughConductor::MaxEvalOverCone(const Vec3& wo, const Cone& cone,
                                      const BsdfContext& ctx) const {
  const Microfacet mf = rough_.At(ctx);
  if (wo.z <= 0) return 0;
  const Cone& c = cone;
  if (MaxCosTo(c, Vec3(0, 0, 1)) == 0) return 0;  // the whole cone is below the horizon
  Cone h;
  if (!HalfVectorCone(wo, c, &h)) return kInfinity;
  // F G ≤ 1: Eval ≤ ks D(h) / (4 cosθo).
  return ks_->Eval(ctx.tex()).Max() * MaxDOverCone(mf, h) / (4 * wo.z);
}

}  // namespace bdlc

namespace bdlc {

std::optional<LobeBound> RoughConductor::BoundingLobe(const Vec3& wo, const BsdfContext& ctx) const {
  const Microfacet mf = rough_.At(ctx);
  if (wo.z <= 0) return LobeBound{};
  DistributionBound d = BoundOfD(mf);
  // F G ≤ 1: Eval ≤ ks D(h) / (4 cosθo), and θh ≥ δ/2 (see Ward::BoundingLobe).
  return LobeBound{0, Vec3(-wo.x, -wo.y, wo.z), ks_->Eval(ctx.tex()).Max() * d.scale / (4 * wo.z),
                   d.rate, d.shape};
}

}  // namespace bdlc
