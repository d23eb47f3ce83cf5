// A subsurface-scattering material (ALGORITHM.md §6): its BSSRDF is two
// vertices joined by a subsurface segment,
//   S(x_i, ω_i, x_o, ω_o) |cos_i| |cos_o| = s(x_i, ω_i) · π g(|x_i − x_o|) · s(x_o, ω_o),
//   s(x, ω) = √A(x) · F_t(cos) / √c · |cos| / π,
// with A the albedo (the flat surface's total diffuse reflectance), g the
// diffusion profile, F_t the boundary's Fresnel transmittance and
// c = 1 − F_dr(η) its hemispherical mean, so that light entering a flat
// surface leaves it with A · F_t(cos_i) whatever η. At η = 1, s is the
// paper's (√A/π)|cos| and nothing reflects at the boundary; otherwise the
// boundary also reflects specularly with F_r = 1 − F_t (a delta lobe).
//
// As a Bsdf the material is that boundary alone: its delta reflection (or
// nothing). The lobe kSubsurface marks it; methods that render subsurface
// scattering enter the segment with probability F_t, and the exit vertex
// scatters by exit(), a Bsdf of its own, so that VPLs and VPSs at exits
// need nothing new.
#pragma once

#include "renderer/materials/bsdf.h"
#include "renderer/subsurface/diffusion_profile.h"
#include "renderer/textures/texture.h"

namespace bdlc {

class SubsurfaceMaterial;

// The exit vertex's scattering: Eval(wo, wi) = s(x, wi) for every wo (the
// path arrives from inside); +z is the side the path leaves on.
class SubsurfaceExit final : public Bsdf {
 public:
  // Lambertian at η = 1; otherwise F_t shapes it, which no cosine lobe of
  // 1/π bounds: glossy, as far as the bounds are concerned.
  SubsurfaceExit(const SubsurfaceMaterial& material, bool lambertian)
      : Bsdf(lambertian ? kDiffuseReflection : kGlossyReflection), m_(material) {}
  Color Eval(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const override;
  float Pdf(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const override;
  std::optional<BsdfSample> Sample(const Vec3& wo, float u_lobe, Vec2 u,
                                   const BsdfContext& ctx) const override;
  Color Albedo(const Vec3& wo, const BsdfContext& ctx) const override;
  float MaxEvalOverCone(const Vec3& wo, const Cone& cone, const BsdfContext& ctx) const override;
  std::optional<LobeBound> BoundingLobe(const Vec3& wo, const BsdfContext& ctx) const override;

 private:
  const SubsurfaceMaterial& m_;
};

class SubsurfaceMaterial final : public Bsdf {
 public:
  // `albedo` in [0, 1] per channel, at most `max_albedo` anywhere (for
  // bounds); `eta` = η_inside / η_outside > 0.
  SubsurfaceMaterial(DiffusionProfile profile, TextureRef albedo, float eta, float max_albedo = 1);
  SubsurfaceMaterial(const SubsurfaceMaterial&) = delete;
  SubsurfaceMaterial& operator=(const SubsurfaceMaterial&) = delete;

  const DiffusionProfile& profile() const { return profile_; }
  float eta() const { return eta_; }
  const Bsdf& exit() const { return exit_; }

  // c = 1 − F_dr(η): the boundary's F_t averaged over the cosine-weighted hemisphere.
  float mean_transmittance() const { return mean_transmittance_; }
  // F_r at the boundary for cos = |ω·n| (0 at η = 1).
  float Reflectance(float cos) const;
  // s(x, ω) / |cos| · π = √A(x) · F_t(cos) / √c: what a path gains on
  // entering (or leaving) through a direction of cosine `cos`.
  Color EndWeight(float cos, const BsdfContext& ctx) const;
  // EndWeight / F_t = √A / √c: the entry's weight once the segment has been
  // chosen with probability F_t.
  Color EntryWeight(const BsdfContext& ctx) const;
  // The segment's transit τ = π g(r), per channel.
  Color Transit(float r) const { return profile_.Eval(r) * kPi; }
  // max over the surface of √A / √c (bounds of s).
  float MaxEndWeight() const { return max_end_weight_; }

  // The boundary: specular reflection F_r, delta.
  std::optional<BsdfSample> Sample(const Vec3& wo, float u_lobe, Vec2 u,
                                   const BsdfContext& ctx) const override;
  Color Eval(const Vec3&, const Vec3&, const BsdfContext&) const override { return {}; }
  float Pdf(const Vec3&, const Vec3&, const BsdfContext&) const override { return 0; }
  // F_r plus what the segment returns from a flat surface, A · F_t.
  Color Albedo(const Vec3& wo, const BsdfContext& ctx) const override;
  float MaxEvalOverCone(const Vec3&, const Cone&, const BsdfContext&) const override { return 0; }
  std::optional<LobeBound> BoundingLobe(const Vec3&, const BsdfContext&) const override {
    return LobeBound{};
  }

 private:
  DiffusionProfile profile_;
  TextureRef albedo_;
  float eta_;
  float mean_transmittance_;
  float inv_sqrt_c_;
  float max_end_weight_;
  SubsurfaceExit exit_;
};

// The material of a hit's BSDF when it is a subsurface one, else null.
inline const SubsurfaceMaterial* AsSubsurface(const Bsdf* bsdf) {
  return bsdf && (bsdf->lobes() & kSubsurface) ? static_cast<const SubsurfaceMaterial*>(bsdf) : nullptr;
}

}  // namespace bdlc
