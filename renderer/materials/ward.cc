#include "renderer/materials/ward.h"

#include <algorithm>
#include <cmath>

#include "renderer/materials/cone_bound.h"
#include "renderer/sampling/warp.h"

namespace bdlc {

Ward::Ward(TextureRef diffuse, TextureRef specular, float alpha_u, float alpha_v,
           WardVariant variant)
    : Bsdf(kDiffuseReflection | kGlossyReflection),
      kd_(std::move(diffuse)),
      ks_(std::move(specular)),
      fixed_{alpha_u, alpha_v},
      variant_(variant) {}

Ward::Ward(TextureRef diffuse, TextureRef specular, TextureRef alpha_u, TextureRef alpha_v,
           WardVariant variant)
    : Ward(std::move(diffuse), std::move(specular), 0.1f, 0.1f, variant) {
  au_tex_ = std::move(alpha_u);
  av_tex_ = std::move(alpha_v);
}

Ward::Alpha Ward::AlphaAt(const BsdfContext& ctx) const {
  if (!au_tex_) return fixed_;
  // Below 1e-4 the lobe underflows in float, as for Microfacet.
  TexCoord tc = ctx.tex();
  return {std::max(au_tex_->Eval(tc).Average(), 1e-4f), std::max(av_tex_->Eval(tc).Average(), 1e-4f)};
}

float Ward::SpecularProbability(const BsdfContext& ctx) const {
  float d = kd_->Eval(ctx.tex()).Average(), s = ks_->Eval(ctx.tex()).Average();
  return d + s > 0 ? s / (d + s) : 0.5f;
}

Color Ward::Eval(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const {
  if (wo.z <= 0 || wi.z <= 0) return {};
  Color result = kd_->Eval(ctx.tex()) * kInvPi;
  auto [au, av] = AlphaAt(ctx);
  Vec3 h = wi + wo;
  float exponent = (Sqr(h.x / au) + Sqr(h.y / av)) / Sqr(h.z);
  float spec;
  switch (variant_) {
    case WardVariant::kWard:
      spec = 1 / (4 * kPi * au * av * std::sqrt(wi.z * wo.z));
      break;
    case WardVariant::kWardDuer:
      spec = 1 / (4 * kPi * au * av * wi.z * wo.z);
      break;
    default:
      spec = Dot(h, h) / (kPi * au * av * Sqr(Sqr(h.z)));
      break;
  }
  spec *= std::exp(-exponent);
  // Multiply by cosθi before testing: spec·cosθi is bounded where spec alone
  // may overflow at grazing angles.
  Color value = (result + ks_->Eval(ctx.tex()) * spec) * wi.z;
  return value.IsFinite() ? value : Color();
}

float Ward::SpecularPdf(const Vec3& wo, const Vec3& wi, Alpha a) {
  auto [au, av] = a;
  Vec3 h = Normalize(wi + wo);
  if (!(h.z > 0)) return 0;
  float exponent = (Sqr(h.x / au) + Sqr(h.y / av)) / Sqr(h.z);
  float pdf = std::exp(-exponent) / (4 * kPi * au * av * Dot(h, wo) * h.z * h.z * h.z);
  return std::isfinite(pdf) ? pdf : 0.f;
}

float Ward::Pdf(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const {
  if (wo.z <= 0 || wi.z <= 0) return 0;
  float ps = SpecularProbability(ctx);
  return ps * SpecularPdf(wo, wi, AlphaAt(ctx)) + (1 - ps) * wi.z * kInvPi;
}

std::optional<BsdfSample> Ward::Sample(const Vec3& wo, float u_lobe, Vec2 u,
                                       const BsdfContext& ctx) const {
  if (wo.z <= 0) return std::nullopt;
  Vec3 wi;
  if (u_lobe < SpecularProbability(ctx)) {
    // Walter 2005: φ from the elliptical marginal, then tan²θ_h exponential.
    auto [au, av] = AlphaAt(ctx);
    float phi;
    if (au == av) {
      phi = 2 * kPi * u.y;
    } else {
      phi = std::atan(av / au * std::tan(2 * kPi * u.y + 0.5f * kPi));
      if (u.y > 0.5f) phi += kPi;
    }
    float c = std::cos(phi), s = std::sin(phi);
    float tan2 = -std::log1p(-u.x) / (c * c / (au * au) + s * s / (av * av));
    float cos_h = 1 / std::sqrt(1 + tan2);
    float sin_h = std::sqrt(tan2) * cos_h;  // not sqrt(1 - cos²): that cancels for sharp lobes
    Vec3 h(sin_h * c, sin_h * s, cos_h);
    wi = Reflect(wo, h);
  } else {
    wi = SquareToCosineHemisphere(u);
  }
  if (wi.z <= 0) return std::nullopt;
  return SampleFor(wo, wi, ctx);
}

Color Ward::Albedo(const Vec3& wo, const BsdfContext& ctx) const {
  return wo.z > 0 ? kd_->Eval(ctx.tex()) + ks_->Eval(ctx.tex()) : Color();
}

}  // namespace bdlc

namespace bdlc {

float Ward::MaxEvalOverCone(const Vec3& wo, const Cone& cone,
                            const BsdfContext& ctx) const {
  if (wo.z <= 0) return 0;
  const Cone& c = cone;
  float cos_i = MaxCosTo(c, Vec3(0, 0, 1));
  if (cos_i == 0) return 0;
  float diffuse = kd_->Eval(ctx.tex()).Max() * kInvPi * cos_i;
  float ks = ks_->Eval(ctx.tex()).Max();
  Cone h;
  if (ks == 0) return diffuse;
  float cos_d;  // cos of the largest θd over the cone
  if (!HalfVectorCone(wo, c, &h, &cos_d)) return kInfinity;
  // exp(-(hx²/αu² + hy²/αv²)/hz²) ≤ exp(-tan²θh / α_max²); tan²θh is capped
  // at tan²(1.5 rad), which only loosens the bound.
  float tan2_h = MinAngleTan2(h, Vec3(0, 0, 1));
  float tan2_capped = std::min(tan2_h, Sqr(std::tan(1.5f)));
  auto [au, av] = AlphaAt(ctx);
  float a_max = std::max(au, av);
  float spec;
  switch (variant_) {
    case WardVariant::kWard:  // √cosθi / (4π αu αv √cosθo) · exp
      spec = std::sqrt(cos_i) / (4 * kPi * au * av * std::sqrt(wo.z)) *
             std::exp(-tan2_capped / (a_max * a_max));
      break;
    case WardVariant::kWardDuer:  // 1 / (4π αu αv cosθo) · exp
      spec = 1 / (4 * kPi * au * av * wo.z) *
             std::exp(-tan2_capped / (a_max * a_max));
      break;
    default: {
      // ⟨h,h⟩ / (π αu αv hz⁴) · cosθi with |h| = 2 cos θd:
      // = cosθi exp(..) / (4π αu αv cos²θd cos⁴θh).
      spec = cos_i * MaxGaussianLobeOverCos4FromTan2(tan2_h, a_max) /
             (4 * kPi * au * av * cos_d * cos_d);
      break;
    }
  }
  return diffuse + ks * spec;
}

}  // namespace bdlc

namespace bdlc {

std::optional<LobeBound> Ward::BoundingLobe(const Vec3& wo, const BsdfContext& ctx) const {
  if (wo.z <= 0) return LobeBound{};
  // wi is wo turned by π about h, the mirror direction wo turned by π about
  // the normal: the two half-turns compose to a rotation by 2θh, so the
  // angle δ from wi to the mirror direction is at most 2θh, and the exponent
  // (hx²/αu² + hy²/αv²)/hz² ≥ tan²θh/α_max² ≥ tan²(δ/2)/α_max².
  auto [au, av] = AlphaAt(ctx);
  float a_max = std::max(au, av);
  float norm = ks_->Eval(ctx.tex()).Max() / (4 * kPi * au * av);
  float peak, rate = 1 / (a_max * a_max);
  switch (variant_) {
    case WardVariant::kWard:  // √(cosθi / cosθo)
      peak = norm / std::sqrt(wo.z);
      break;
    case WardVariant::kWardDuer:  // 1 / cosθo
      peak = norm / wo.z;
      break;
    default: {
      // cosθi ⟨h,h⟩ / hz⁴ = cosθi / (|h|² cos⁴θh) with |h|² ≥ (cosθo + cosθi)²,
      // and cosθi / (cosθo + cosθi)² ≤ 1 / (4 cosθo): ≤ exp(..)/(cosθo cos⁴θh) · norm.
      GaussianLobe g = GaussianOverCos4AsGaussian(a_max);
      peak = norm * g.scale / wo.z;
      rate = g.rate;
      break;
    }
  }
  return LobeBound{kd_->Eval(ctx.tex()).Max() * kInvPi, Vec3(-wo.x, -wo.y, wo.z), peak, rate};
}

}  // namespace bdlc
