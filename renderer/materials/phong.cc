#include "renderer/materials/phong.h"

#include <algorithm>
#include <cmath>

#include "renderer/materials/cone_bound.h"
#include "renderer/sampling/warp.h"

namespace bdlc {

Phong::Phong(TextureRef diffuse, TextureRef specular, float exponent)
    : Bsdf(kDiffuseReflection | kGlossyReflection),
      kd_(std::move(diffuse)),
      ks_(std::move(specular)),
      n_(exponent) {}

Phong::Phong(TextureRef diffuse, TextureRef specular, TextureRef exponent)
    : Phong(std::move(diffuse), std::move(specular), 0.f) {
  n_tex_ = std::move(exponent);
}

float Phong::ExponentAt(const BsdfContext& ctx) const {
  return n_tex_ ? std::max(n_tex_->Eval(ctx.tex()).Average(), 0.f) : n_;
}

float Phong::SpecularProbability(const BsdfContext& ctx) const {
  float d = kd_->Eval(ctx.tex()).Average(), s = ks_->Eval(ctx.tex()).Average();
  return d + s > 0 ? s / (d + s) : 0.5f;
}

Color Phong::Eval(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const {
  if (wo.z <= 0 || wi.z <= 0) return {};
  Color result = kd_->Eval(ctx.tex()) * kInvPi;
  // Clamped: rounding can put the dot of unit vectors above 1, which n = 1e4
  // would amplify by 0.1 %.
  float cos_alpha = std::min(1.f, Dot(Reflect(wo, Vec3(0, 0, 1)), wi));
  if (cos_alpha > 0) {
    float n = ExponentAt(ctx);
    result += ks_->Eval(ctx.tex()) * ((n + 2) * kInv2Pi * std::pow(cos_alpha, n));
  }
  return result * wi.z;
}

float Phong::Pdf(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const {
  if (wo.z <= 0 || wi.z <= 0) return 0;
  float ps = SpecularProbability(ctx);
  float cos_alpha = std::min(1.f, Dot(Reflect(wo, Vec3(0, 0, 1)), wi));
  float n = ExponentAt(ctx);
  float spec = cos_alpha > 0 ? (n + 1) * kInv2Pi * std::pow(cos_alpha, n) : 0.f;
  return ps * spec + (1 - ps) * wi.z * kInvPi;
}

std::optional<BsdfSample> Phong::Sample(const Vec3& wo, float u_lobe, Vec2 u,
                                        const BsdfContext& ctx) const {
  if (wo.z <= 0) return std::nullopt;
  Vec3 wi;
  if (u_lobe < SpecularProbability(ctx)) {
    // cos^n lobe about the mirror direction: cos α = u^(1/(n+1)).
    float cos_alpha = std::pow(u.x, 1 / (ExponentAt(ctx) + 1));
    float sin_alpha = SafeSqrt(1 - cos_alpha * cos_alpha);
    float phi = 2 * kPi * u.y;
    Frame lobe = Frame::FromNormal(Reflect(wo, Vec3(0, 0, 1)));
    wi = lobe.ToWorld(Vec3(sin_alpha * std::cos(phi), sin_alpha * std::sin(phi), cos_alpha));
  } else {
    wi = SquareToCosineHemisphere(u);
  }
  if (wi.z <= 0) return std::nullopt;
  return SampleFor(wo, wi, ctx);
}

Color Phong::Albedo(const Vec3& wo, const BsdfContext& ctx) const {
  return wo.z > 0 ? kd_->Eval(ctx.tex()) + ks_->Eval(ctx.tex()) : Color();
}

}  // namespace bdlc

namespace bdlc {

float Phong::MaxEvalOverCone(const Vec3& wo, const Cone& cone,
                             const BsdfContext& ctx) const {
  if (wo.z <= 0) return 0;
  const Cone& c = cone;
  float cos_i = MaxCosTo(c, Vec3(0, 0, 1));
  if (cos_i == 0) return 0;
  float cos_alpha = MaxCosTo(c, Reflect(wo, Vec3(0, 0, 1)));
  float n = ExponentAt(ctx);
  float spec = cos_alpha > 0 ? (n + 2) * kInv2Pi * std::pow(cos_alpha, n) : 0.f;
  return (kd_->Eval(ctx.tex()).Max() * kInvPi + ks_->Eval(ctx.tex()).Max() * spec) * cos_i;
}

}  // namespace bdlc

namespace bdlc {

std::optional<LobeBound> Phong::BoundingLobe(const Vec3& wo, const BsdfContext& ctx) const {
  if (wo.z <= 0) return LobeBound{};
  // cos^n δ = ((1 − t)/(1 + t))^n ≤ e^{−2nt}, t = tan²(δ/2), since
  // ln((1 − t)/(1 + t)) = −2 artanh t ≤ −2t; cos θi ≤ 1.
  float n = ExponentAt(ctx);
  return LobeBound{kd_->Eval(ctx.tex()).Max() * kInvPi, Reflect(wo, Vec3(0, 0, 1)),
                   ks_->Eval(ctx.tex()).Max() * (n + 2) * kInv2Pi, 2 * n};
}

}  // namespace bdlc
