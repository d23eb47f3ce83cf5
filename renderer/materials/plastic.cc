#include "renderer/materials/plastic.h"

#include "renderer/materials/fresnel.h"
#include "renderer/materials/cone_bound.h"
#include "renderer/sampling/warp.h"

namespace bdlc {

Plastic::Plastic(PlasticParams params, std::optional<Roughness> distribution)
    : Bsdf(kDiffuseReflection | (distribution ? kGlossyReflection : kDeltaReflection)),
      p_(std::move(params)),
      rough_(std::move(distribution)),
      fdr_int_(FresnelDiffuseReflectance(1 / p_.eta)) {}

float Plastic::SpecularProbability(float cos_o, const BsdfContext& ctx) const {
  float d = p_.diffuse->Eval(ctx.tex()).Average(), s = p_.specular->Eval(ctx.tex()).Average();
  float weight = d + s > 0 ? s / (d + s) : 0.5f;
  float f = FresnelDielectric(cos_o, p_.eta);
  float num = f * weight, den = num + (1 - f) * (1 - weight);
  return den > 0 ? num / den : 0.f;
}

Color Plastic::Base(const BsdfContext& ctx) const {
  Color rho = p_.diffuse->Eval(ctx.tex());
  return p_.nonlinear ? rho / (Color(1.f) - rho * fdr_int_) : rho / (1 - fdr_int_);
}

Color Plastic::DiffusePart(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const {
  Color base = Base(ctx);
  float fi = FresnelDielectric(wi.z, p_.eta), fo = FresnelDielectric(wo.z, p_.eta);
  return base * ((1 - fi) * (1 - fo) * kInvPi / (p_.eta * p_.eta) * wi.z);
}

Color Plastic::Eval(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const {
  std::optional<Microfacet> mf;
  if (rough_) mf = rough_->At(ctx);
  if (wo.z <= 0 || wi.z <= 0) return {};
  Color result = DiffusePart(wo, wi, ctx);
  if (mf) {
    Vec3 m = Normalize(wo + wi);
    float d = mf->D(m);
    if (d > 0) {
      float f = FresnelDielectric(Dot(wi, m), p_.eta);
      result += p_.specular->Eval(ctx.tex()) * (f * d * mf->G(wo, wi, m) / (4 * wo.z));
    }
  }
  return result;
}

float Plastic::Pdf(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const {
  std::optional<Microfacet> mf;
  if (rough_) mf = rough_->At(ctx);
  if (wo.z <= 0 || wi.z <= 0) return 0;
  float ps = SpecularProbability(wo.z, ctx);
  float pdf = (1 - ps) * wi.z * kInvPi;
  if (mf) {
    Vec3 m = Normalize(wo + wi);
    float dot = Dot(wo, m);
    if (dot > 0) pdf += ps * mf->Pdf(wo, m) / (4 * dot);
  }
  return pdf;
}

std::optional<BsdfSample> Plastic::Sample(const Vec3& wo, float u_lobe, Vec2 u,
                                          const BsdfContext& ctx) const {
  std::optional<Microfacet> mf;
  if (rough_) mf = rough_->At(ctx);
  if (wo.z <= 0) return std::nullopt;
  float ps = SpecularProbability(wo.z, ctx);
  if (u_lobe < ps && !mf) {
    float f = FresnelDielectric(wo.z, p_.eta);
    return BsdfSample{Vec3(-wo.x, -wo.y, wo.z), p_.specular->Eval(ctx.tex()) * (f / ps), ps, true};
  }
  Vec3 wi = u_lobe < ps ? Reflect(wo, mf->Sample(wo, u)) : SquareToCosineHemisphere(u);
  if (wi.z <= 0) return std::nullopt;
  return SampleFor(wo, wi, ctx);
}

Color Plastic::Albedo(const Vec3& wo, const BsdfContext& ctx) const {
  if (!(wo.z > 0)) return {};
  float f = FresnelDielectric(wo.z, p_.eta);
  return p_.specular->Eval(ctx.tex()) * f + p_.diffuse->Eval(ctx.tex()) * (1 - f);
}

}  // namespace bdlc

namespace bdlc {

float Plastic::MaxEvalOverCone(const Vec3& wo, const Cone& cone,
                               const BsdfContext& ctx) const {
  std::optional<Microfacet> mf;
  if (rough_) mf = rough_->At(ctx);
  if (wo.z <= 0) return 0;
  const Cone& c = cone;
  float cos_i = MaxCosTo(c, Vec3(0, 0, 1));
  if (cos_i == 0) return 0;
  // Diffuse layer: 1 - F(θi) is largest where θi is smallest.
  Color base = Base(ctx);
  float t_i = 1 - FresnelDielectric(cos_i, p_.eta), t_o = 1 - FresnelDielectric(wo.z, p_.eta);
  float bound = base.Max() * kInvPi / (p_.eta * p_.eta) * t_i * t_o * cos_i;
  if (mf) {
    // Coat: F D G / (4 cosθo), G ≤ 1, F(θd) largest at the largest θd.
    Cone h;
    float cos_d_min;
    if (!HalfVectorCone(wo, c, &h, &cos_d_min)) return kInfinity;
    float f_max = FresnelDielectric(cos_d_min, p_.eta);
    bound += p_.specular->Eval(ctx.tex()).Max() * f_max *
             MaxDOverCone(*mf, h) / (4 * wo.z);
  }
  return bound;
}

}  // namespace bdlc

namespace bdlc {

std::optional<LobeBound> Plastic::BoundingLobe(const Vec3& wo, const BsdfContext& ctx) const {
  std::optional<Microfacet> mf;
  if (rough_) mf = rough_->At(ctx);
  if (wo.z <= 0) return LobeBound{};
  // Diffuse layer with 1 − F(θi) ≤ 1; the coat as a rough conductor with F ≤ 1.
  Color base = Base(ctx);
  float t_o = 1 - FresnelDielectric(wo.z, p_.eta);
  LobeBound b{base.Max() * kInvPi / (p_.eta * p_.eta) * t_o};
  if (!mf) return b;  // a smooth coat is a delta lobe
  DistributionBound d = BoundOfD(*mf);
  b.axis = Vec3(-wo.x, -wo.y, wo.z);
  b.peak = p_.specular->Eval(ctx.tex()).Max() * d.scale / (4 * wo.z);
  b.rate = d.rate;
  b.shape = d.shape;
  return b;
}

}  // namespace bdlc
