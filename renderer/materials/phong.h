// Mitsuba's modified Phong (Lafortune & Willems 1994, energy-normalised):
//   f = kd/π + ks (n+2)/(2π) max(0, cos α)^n,  α = angle(wi, reflect(wo)).
// Sampling mixes a cosine lobe and a cos^n lobe about the mirror direction
// in proportion to the mean of kd and ks. The exponent n may be a texture
// (its channels' mean at the point, at least 0).
#pragma once

#include "renderer/materials/bsdf.h"
#include "renderer/textures/texture.h"

namespace bdlc {

class Phong final : public Bsdf {
 public:
  Phong(TextureRef diffuse, TextureRef specular, float exponent);
  Phong(TextureRef diffuse, TextureRef specular, TextureRef exponent);
  Color Eval(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const override;
  float Pdf(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const override;
  std::optional<BsdfSample> Sample(const Vec3& wo, float u_lobe, Vec2 u,
                                   const BsdfContext& ctx) const override;
  Color Albedo(const Vec3& wo, const BsdfContext& ctx) const override;
  float MaxEvalOverCone(const Vec3& wo, const Cone& cone,
                        const BsdfContext& ctx) const override;
  std::optional<LobeBound> BoundingLobe(const Vec3& wo, const BsdfContext& ctx) const override;

 private:
  float SpecularProbability(const BsdfContext& ctx) const;
  float ExponentAt(const BsdfContext& ctx) const;

  TextureRef kd_, ks_;
  float n_;
  TextureRef n_tex_;  // null: n_
};

}  // namespace bdlc
