#include "renderer/materials/dielectric.h"

#include <cmath>

#include "renderer/materials/fresnel.h"

namespace bdlc {
namespace {

// Refracts `wo` through the surface with normal `m` (both local); cos_t is
// the signed cosine returned by FresnelDielectric for Dot(wo, m).
Vec3 Refract(const Vec3& wo, const Vec3& m, float eta, float cos_t) {
  float eta_ti = cos_t < 0 ? 1 / eta : eta;  // η_i / η_t
  return m * (Dot(wo, m) * eta_ti + cos_t) - wo * eta_ti;
}

// Radiance is compressed by (η_i/η_t)² when it crosses into a denser medium.
float RadianceScale(float cos_t, float eta, Transport mode) {
  if (mode == Transport::kImportance) return 1;
  float eta_ti = cos_t < 0 ? 1 / eta : eta;
  return eta_ti * eta_ti;
}

}  // namespace

Dielectric::Dielectric(DielectricParams params)
    : DeltaBsdf(kDeltaReflection | kDeltaTransmission), p_(std::move(params)) {}

std::optional<BsdfSample> Dielectric::Sample(const Vec3& wo, float u_lobe, Vec2,
                                             const BsdfContext& ctx) const {
  float cos_t;
  float f = FresnelDielectric(wo.z, p_.eta, &cos_t);
  if (u_lobe < f) {
    return BsdfSample{Vec3(-wo.x, -wo.y, wo.z), p_.specular_reflectance->Eval(ctx.tex()), f, true};
  }
  Vec3 wi = Refract(wo, Vec3(0, 0, 1), p_.eta, cos_t);
  float scale = RadianceScale(cos_t, p_.eta, ctx.mode);
  return BsdfSample{wi, p_.specular_transmittance->Eval(ctx.tex()) * scale, 1 - f, true,
                    cos_t < 0 ? p_.eta : 1 / p_.eta};
}

Color Dielectric::Albedo(const Vec3& wo, const BsdfContext& ctx) const {
  float f = FresnelDielectric(wo.z, p_.eta);
  return p_.specular_reflectance->Eval(ctx.tex()) * f +
         p_.specular_transmittance->Eval(ctx.tex()) * (1 - f);
}

ThinDielectric::ThinDielectric(DielectricParams params)
    : DeltaBsdf(kDeltaReflection | kDeltaTransmission), p_(std::move(params)) {}

float ThinDielectric::Reflectance(float cos_o) const {
  // Both faces of the slab, all internal bounces: R + T²R / (1 - R²).
  float r = FresnelDielectric(std::abs(cos_o), p_.eta);
  float t = 1 - r;
  return r < 1 ? r + t * t * r / (1 - r * r) : 1.f;
}

std::optional<BsdfSample> ThinDielectric::Sample(const Vec3& wo, float u_lobe, Vec2,
                                                 const BsdfContext& ctx) const {
  float r = Reflectance(wo.z);
  if (u_lobe < r)
    return BsdfSample{Vec3(-wo.x, -wo.y, wo.z), p_.specular_reflectance->Eval(ctx.tex()), r, true};
  return BsdfSample{-wo, p_.specular_transmittance->Eval(ctx.tex()), 1 - r, true};
}

Color ThinDielectric::Albedo(const Vec3& wo, const BsdfContext& ctx) const {
  float r = Reflectance(wo.z);
  return p_.specular_reflectance->Eval(ctx.tex()) * r +
         p_.specular_transmittance->Eval(ctx.tex()) * (1 - r);
}

RoughDielectric::RoughDielectric(DielectricParams params, Roughness distribution)
    : Bsdf(kGlossyReflection | kGlossyTransmission), p_(std::move(params)), rough_(std::move(distribution)) {}

namespace {
// Generalised half vector (Walter et al. 2007, eq. 16), oriented to +z.
// Returns false for configurations with no valid microfacet.
bool HalfVector(const Vec3& wo, const Vec3& wi, float eta, Vec3* m, bool* reflect) {
  *reflect = wo.z * wi.z > 0;
  float eta_rel = *reflect ? 1.f : (wo.z > 0 ? eta : 1 / eta);
  Vec3 h = wo + wi * eta_rel;
  float len2 = LengthSquared(h);
  if (!(len2 > 0)) return false;
  h = h / std::sqrt(len2);
  if (h.z < 0) h = -h;
  *m = h;
  return h.z > 0;
}
}  // namespace

Color RoughDielectric::Eval(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const {
  const Microfacet mf = rough_.At(ctx);
  if (wo.z == 0 || wi.z == 0) return {};
  Vec3 m;
  bool reflect;
  if (!HalfVector(wo, wi, p_.eta, &m, &reflect)) return {};
  float d = mf.D(m);
  if (d == 0) return {};
  float cos_t;
  float f = FresnelDielectric(Dot(wo, m), p_.eta, &cos_t);
  float g = mf.G(wo, wi, m);
  if (g == 0) return {};
  if (reflect) {
    return p_.specular_reflectance->Eval(ctx.tex()) * (f * d * g / (4 * std::abs(wo.z)));
  }
  float eta_rel = wo.z > 0 ? p_.eta : 1 / p_.eta;
  float denom = Dot(wo, m) + eta_rel * Dot(wi, m);
  if (denom == 0) return {};
  float value = (1 - f) * d * g * eta_rel * eta_rel * Dot(wo, m) * Dot(wi, m) /
                (wo.z * denom * denom);
  float scale = ctx.mode == Transport::kRadiance ? 1 / (eta_rel * eta_rel) : 1.f;
  Color c = p_.specular_transmittance->Eval(ctx.tex()) * std::abs(value * scale);
  return c.IsFinite() ? c : Color();
}

float RoughDielectric::Pdf(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const {
  const Microfacet mf = rough_.At(ctx);
  if (wo.z == 0 || wi.z == 0) return 0;
  Vec3 m;
  bool reflect;
  if (!HalfVector(wo, wi, p_.eta, &m, &reflect)) return 0;
  // Facets that face away from wo or wi cannot produce this pair.
  if (Dot(wo, m) * wo.z <= 0 || Dot(wi, m) * wi.z <= 0) return 0;
  float f = FresnelDielectric(Dot(wo, m), p_.eta);
  Vec3 wo_up = wo.z > 0 ? wo : -wo;
  float pdf_m = mf.Pdf(wo_up, m);
  float jacobian;
  float prob;
  if (reflect) {
    jacobian = 1 / (4 * std::abs(Dot(wi, m)));
    prob = f;
  } else {
    float eta_rel = wo.z > 0 ? p_.eta : 1 / p_.eta;
    float denom = Dot(wo, m) + eta_rel * Dot(wi, m);
    jacobian = eta_rel * eta_rel * std::abs(Dot(wi, m)) / (denom * denom);
    prob = 1 - f;
  }
  float pdf = pdf_m * prob * jacobian;
  return std::isfinite(pdf) ? pdf : 0.f;
}

std::optional<BsdfSample> RoughDielectric::Sample(const Vec3& wo, float u_lobe, Vec2 u,
                                                  const BsdfContext& ctx) const {
  const Microfacet mf = rough_.At(ctx);
  if (wo.z == 0) return std::nullopt;
  Vec3 wo_up = wo.z > 0 ? wo : -wo;
  Vec3 m = mf.Sample(wo_up, u);
  float cos_t;
  float f = FresnelDielectric(Dot(wo, m), p_.eta, &cos_t);
  Vec3 wi;
  float eta = 1;
  if (u_lobe < f) {
    wi = Reflect(wo, m);
    if (wi.z * wo.z <= 0) return std::nullopt;
  } else {
    if (cos_t == 0) return std::nullopt;
    wi = Refract(wo, m, p_.eta, cos_t);
    if (wi.z * wo.z >= 0) return std::nullopt;
    eta = cos_t < 0 ? p_.eta : 1 / p_.eta;
  }
  return SampleFor(wo, wi, ctx, eta);
}

Color RoughDielectric::Albedo(const Vec3& wo, const BsdfContext& ctx) const {
  float f = FresnelDielectric(wo.z, p_.eta);
  return p_.specular_reflectance->Eval(ctx.tex()) * f +
         p_.specular_transmittance->Eval(ctx.tex()) * (1 - f);
}

}  // namespace bdlc
