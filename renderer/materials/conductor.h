// Smooth and rough conductors.
//
// Conductor: a perfect mirror with complex Fresnel reflectance (delta lobe).
// RoughConductor: Cook-Torrance microfacet reflection (Walter et al. 2007),
//   f = F(wi·m) D(m) G(wo, wi, m) / (4 cosθo cosθi) · specular_reflectance.
// A conductor with `perfect_mirror` has F = 1 (Mitsuba's material "none").
#pragma once

#include "renderer/materials/bsdf.h"
#include "renderer/materials/microfacet.h"
#include "renderer/materials/roughness.h"
#include "renderer/textures/texture.h"

namespace bdlc {

struct ConductorIor {
  Color eta{0.f}, k{1.f};
  bool perfect_mirror = false;
};

class Conductor final : public DeltaBsdf {
 public:
  Conductor(ConductorIor ior, TextureRef specular_reflectance);
  std::optional<BsdfSample> Sample(const Vec3& wo, float u_lobe, Vec2 u,
                                   const BsdfContext& ctx) const override;
  Color Albedo(const Vec3& wo, const BsdfContext& ctx) const override;

 private:
  ConductorIor ior_;
  TextureRef ks_;
};

class RoughConductor final : public Bsdf {
 public:
  RoughConductor(Roughness distribution, ConductorIor ior, TextureRef specular_reflectance);
  Color Eval(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const override;
  float Pdf(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const override;
  std::optional<BsdfSample> Sample(const Vec3& wo, float u_lobe, Vec2 u,
                                   const BsdfContext& ctx) const override;
  Color Albedo(const Vec3& wo, const BsdfContext& ctx) const override;
  float MaxEvalOverCone(const Vec3& wo, const Cone& cone,
                        const BsdfContext& ctx) const override;
  std::optional<LobeBound> BoundingLobe(const Vec3& wo, const BsdfContext& ctx) const override;

 private:
  Color Fresnel(float cos_i) const;

  Roughness rough_;
  ConductorIor ior_;
  TextureRef ks_;
};

}  // namespace bdlc
