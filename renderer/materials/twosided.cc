#include "renderer/materials/twosided.h"

namespace bdlc {
namespace {
Vec3 FlipZ(const Vec3& v) { return {v.x, v.y, -v.z}; }
}  // namespace

TwoSided::TwoSided(std::shared_ptr<const Bsdf> front, std::shared_ptr<const Bsdf> back)
    : Bsdf(front->lobes() | back->lobes()), front_(std::move(front)), back_(std::move(back)) {}

Color TwoSided::Eval(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const {
  return wo.z >= 0 ? front_->Eval(wo, wi, ctx) : back_->Eval(FlipZ(wo), FlipZ(wi), ctx);
}

float TwoSided::Pdf(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const {
  return wo.z >= 0 ? front_->Pdf(wo, wi, ctx) : back_->Pdf(FlipZ(wo), FlipZ(wi), ctx);
}

std::optional<BsdfSample> TwoSided::Sample(const Vec3& wo, float u_lobe, Vec2 u,
                                           const BsdfContext& ctx) const {
  if (wo.z >= 0) return front_->Sample(wo, u_lobe, u, ctx);
  auto s = back_->Sample(FlipZ(wo), u_lobe, u, ctx);
  if (s) s->wi = FlipZ(s->wi);
  return s;
}

Color TwoSided::Albedo(const Vec3& wo, const BsdfContext& ctx) const {
  return wo.z >= 0 ? front_->Albedo(wo, ctx) : back_->Albedo(FlipZ(wo), ctx);
}

}  // namespace bdlc

namespace bdlc {

float TwoSided::MaxEvalOverCone(const Vec3& wo, const Cone& cone,
                                const BsdfContext& ctx) const {
  if (wo.z >= 0) return front_->MaxEvalOverCone(wo, cone, ctx);
  Cone mirrored{Vec3(cone.axis.x, cone.axis.y, -cone.axis.z), cone.cos_half, cone.sin_half};
  return back_->MaxEvalOverCone(Vec3(wo.x, wo.y, -wo.z), mirrored, ctx);
}

std::optional<LobeBound> TwoSided::BoundingLobe(const Vec3& wo, const BsdfContext& ctx) const {
  // Mirroring keeps the cosine lobe on wo's side, as the contract's sign(wo.z) says.
  if (wo.z >= 0) return front_->BoundingLobe(wo, ctx);
  std::optional<LobeBound> b = back_->BoundingLobe(Vec3(wo.x, wo.y, -wo.z), ctx);
  if (b) b->axis.z = -b->axis.z;
  return b;
}

}  // namespace bdlc
