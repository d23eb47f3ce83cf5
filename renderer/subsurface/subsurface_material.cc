#include "renderer/subsurface/subsurface_material.h"

#include <algorithm>
#include <cmath>

#include "renderer/materials/cone_bound.h"
#include "renderer/materials/fresnel.h"
#include "renderer/sampling/warp.h"

namespace bdlc {

SubsurfaceMaterial::SubsurfaceMaterial(DiffusionProfile profile, TextureRef albedo, float eta,
                                       float max_albedo)
    : Bsdf(kSubsurface | (eta != 1 ? kDeltaReflection : 0u)),
      profile_(profile),
      albedo_(std::move(albedo)),
      eta_(eta),
      mean_transmittance_(eta != 1 ? 1 - FresnelDiffuseReflectance(eta) : 1.f),
      inv_sqrt_c_(1 / std::sqrt(mean_transmittance_)),
      max_end_weight_(std::sqrt(max_albedo) * inv_sqrt_c_),
      exit_(*this, eta == 1) {}

float SubsurfaceMaterial::Reflectance(float cos) const {
  return eta_ == 1 ? 0.f : FresnelDielectric(std::min(std::abs(cos), 1.f), eta_);
}

Color SubsurfaceMaterial::EntryWeight(const BsdfContext& ctx) const {
  // A texture's texels may stray above 1 (the loader checks its mean).
  Color a = albedo_->Eval(ctx.tex());
  auto root = [](float v) { return std::sqrt(std::min(v, 1.f)); };
  return Color(root(a.r), root(a.g), root(a.b)) * inv_sqrt_c_;
}

Color SubsurfaceMaterial::EndWeight(float cos, const BsdfContext& ctx) const {
  return EntryWeight(ctx) * (1 - Reflectance(cos));
}

std::optional<BsdfSample> SubsurfaceMaterial::Sample(const Vec3& wo, float, Vec2,
                                                     const BsdfContext&) const {
  float fr = Reflectance(wo.z);
  if (!(fr > 0) || wo.z == 0) return std::nullopt;
  return BsdfSample{Vec3(-wo.x, -wo.y, wo.z), Color(fr), 1, true};
}

Color SubsurfaceMaterial::Albedo(const Vec3& wo, const BsdfContext& ctx) const {
  if (wo.z <= 0) return {};
  float fr = Reflectance(wo.z);
  return albedo_->Eval(ctx.tex()) * (1 - fr) + Color(fr);
}

Color SubsurfaceExit::Eval(const Vec3&, const Vec3& wi, const BsdfContext& ctx) const {
  if (wi.z <= 0) return {};
  return m_.EndWeight(wi.z, ctx) * (wi.z * kInvPi);
}

float SubsurfaceExit::Pdf(const Vec3&, const Vec3& wi, const BsdfContext&) const {
  return wi.z > 0 ? wi.z * kInvPi : 0.f;
}

std::optional<BsdfSample> SubsurfaceExit::Sample(const Vec3&, float, Vec2 u, const BsdfContext& ctx) const {
  Vec3 wi = SquareToCosineHemisphere(u);
  if (wi.z <= 0) return std::nullopt;
  return BsdfSample{wi, m_.EndWeight(wi.z, ctx), wi.z * kInvPi};
}

// ∫ s dω = √A / √c · (1 − F_dr) = √A √c.
Color SubsurfaceExit::Albedo(const Vec3&, const BsdfContext& ctx) const {
  return m_.EntryWeight(ctx) * m_.mean_transmittance();
}

float SubsurfaceExit::MaxEvalOverCone(const Vec3&, const Cone& cone, const BsdfContext& ctx) const {
  return m_.EntryWeight(ctx).Max() * kInvPi * MaxCosTo(cone, Vec3(0, 0, 1));
}

std::optional<LobeBound> SubsurfaceExit::BoundingLobe(const Vec3&, const BsdfContext& ctx) const {
  return LobeBound{.cosine = m_.EntryWeight(ctx).Max() * kInvPi};
}

}  // namespace bdlc
