// Lambertian reflector: f = ρ/π, cosine-weighted sampling.
#pragma once

#include "renderer/materials/bsdf.h"
#include "renderer/textures/texture.h"

namespace bdlc {

class Diffuse final : public Bsdf {
 public:
  explicit Diffuse(TextureRef reflectance);
  Color Eval(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const override;
  float Pdf(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const override;
  std::optional<BsdfSample> Sample(const Vec3& wo, float u_lobe, Vec2 u,
                                   const BsdfContext& ctx) const override;
  Color Albedo(const Vec3& wo, const BsdfContext& ctx) const override;
  float MaxEvalOverCone(const Vec3& wo, const Cone& cone,
                        const BsdfContext& ctx) const override;
  std::optional<LobeBound> BoundingLobe(const Vec3& wo, const BsdfContext& ctx) const override;

 private:
  TextureRef reflectance_;
};

}  // namespace bdlc
