// Dielectric interfaces: smooth (delta reflection + refraction), thin (a
// slab with internal reflections, no bending), and rough (microfacet
// reflection + transmission, Walter et al. 2007). eta = int_ior / ext_ior;
// the local +z side is the exterior.
#pragma once

#include "renderer/materials/bsdf.h"
#include "renderer/materials/microfacet.h"
#include "renderer/materials/roughness.h"
#include "renderer/textures/texture.h"

namespace bdlc {

struct DielectricParams {
  float eta = 1.5046f / 1.000277f;
  TextureRef specular_reflectance, specular_transmittance;
};

class Dielectric final : public DeltaBsdf {
 public:
  explicit Dielectric(DielectricParams params);
  std::optional<BsdfSample> Sample(const Vec3& wo, float u_lobe, Vec2 u,
                                   const BsdfContext& ctx) const override;
  Color Albedo(const Vec3& wo, const BsdfContext& ctx) const override;

 private:
  DielectricParams p_;
};

class ThinDielectric final : public DeltaBsdf {
 public:
  explicit ThinDielectric(DielectricParams params);
  std::optional<BsdfSample> Sample(const Vec3& wo, float u_lobe, Vec2 u,
                                   const BsdfContext& ctx) const override;
  Color Albedo(const Vec3& wo, const BsdfContext& ctx) const override;

 private:
  float Reflectance(float cos_o) const;
  DielectricParams p_;
};

class RoughDielectric final : public Bsdf {
 public:
  RoughDielectric(DielectricParams params, Roughness distribution);
  Color Eval(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const override;
  float Pdf(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const override;
  std::optional<BsdfSample> Sample(const Vec3& wo, float u_lobe, Vec2 u,
                                   const BsdfContext& ctx) const override;
  Color Albedo(const Vec3& wo, const BsdfContext& ctx) const override;

 private:
  DielectricParams p_;
  Roughness rough_;
};

}  // namespace bdlc
