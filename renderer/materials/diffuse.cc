#include "renderer/materials/diffuse.h"

#include "renderer/materials/cone_bound.h"
#include "renderer/sampling/warp.h"

namespace bdlc {

Diffuse::Diffuse(TextureRef reflectance)
    : Bsdf(kDiffuseReflection), reflectance_(std::move(reflectance)) {}

Color Diffuse::Eval(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const {
  if (wo.z <= 0 || wi.z <= 0) return {};
  return reflectance_->Eval(ctx.tex()) * (wi.z * kInvPi);
}

float Diffuse::Pdf(const Vec3& wo, const Vec3& wi, const BsdfContext&) const {
  if (wo.z <= 0 || wi.z <= 0) return 0;
  return wi.z * kInvPi;
}

std::optional<BsdfSample> Diffuse::Sample(const Vec3& wo, float, Vec2 u,
                                          const BsdfContext& ctx) const {
  if (wo.z <= 0) return std::nullopt;
  Vec3 wi = SquareToCosineHemisphere(u);
  if (wi.z <= 0) return std::nullopt;
  return BsdfSample{wi, reflectance_->Eval(ctx.tex()), wi.z * kInvPi};
}

Color Diffuse::Albedo(const Vec3& wo, const BsdfContext& ctx) const {
  return wo.z > 0 ? reflectance_->Eval(ctx.tex()) : Color();
}

std::optional<LobeBound> Diffuse::BoundingLobe(const Vec3& wo, const BsdfContext& ctx) const {
  return LobeBound{.cosine = wo.z > 0 ? reflectance_->Eval(ctx.tex()).Max() * kInvPi : 0.f};
}

}  // namespace bdlc

namespace bdlc {

float Diffuse::MaxEvalOverCone(const Vec3& wo, const Cone& cone,
                               const BsdfContext& ctx) const {
  if (wo.z <= 0) return 0;
  return reflectance_->Eval(ctx.tex()).Max() * kInvPi * MaxCosTo(cone, Vec3(0, 0, 1));
}

}  // namespace bdlc
