// Dielectric-coated diffuse materials, after Mitsuba's `plastic` and
// `roughplastic`: a specular (smooth or microfacet) dielectric layer over a
// Lambertian base, with internal reflections of the base summed in closed form:
//   f_diffuse = ρ' (1 - F(θi)) (1 - F(θo)) / (π η²),
//   ρ' = ρ / (1 - F_dr)       (linear), or  ρ / (1 - ρ F_dr)  (nonlinear),
// F_dr the internal diffuse Fresnel reflectance. For the rough variant the
// layer's transmittance is approximated by the smooth Fresnel term (Mitsuba
// tabulates the rough one); the error grows with roughness.
#pragma once

#include <optional>

#include "renderer/materials/bsdf.h"
#include "renderer/materials/microfacet.h"
#include "renderer/materials/roughness.h"
#include "renderer/textures/texture.h"

namespace bdlc {

struct PlasticParams {
  TextureRef diffuse, specular;
  float eta = 1.49f / 1.000277f;  // int_ior / ext_ior
  bool nonlinear = false;
};

class Plastic final : public Bsdf {
 public:
  // No distribution: smooth coat (a delta lobe); otherwise a rough one.
  Plastic(PlasticParams params, std::optional<Roughness> distribution);
  Color Eval(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const override;
  float Pdf(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const override;
  std::optional<BsdfSample> Sample(const Vec3& wo, float u_lobe, Vec2 u,
                                   const BsdfContext& ctx) const override;
  Color Albedo(const Vec3& wo, const BsdfContext& ctx) const override;
  float MaxEvalOverCone(const Vec3& wo, const Cone& cone,
                        const BsdfContext& ctx) const override;
  std::optional<LobeBound> BoundingLobe(const Vec3& wo, const BsdfContext& ctx) const override;

 private:
  float SpecularProbability(float cos_o, const BsdfContext& ctx) const;
  // The base reflectance with the layer's internal reflections summed: ρ'.
  Color Base(const BsdfContext& ctx) const;
  Color DiffusePart(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const;

  PlasticParams p_;
  std::optional<Roughness> rough_;
  float fdr_int_;
};

}  // namespace bdlc
