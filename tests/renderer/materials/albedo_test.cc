// Directional albedo of every glossy material against closed forms: the
// integral of Eval (f · |cos θi|) over incident directions, by quadrature
// that never calls Sample or Pdf — an oracle independent of the sampling
// code, which the chi-square tests check only against Pdf, and of
// NeverGainsEnergy, an upper bound that a material losing a fifth passes.
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/core/frame.h"
#include "renderer/materials/conductor.h"
#include "renderer/materials/dielectric.h"
#include "renderer/materials/diffuse.h"
#include "renderer/materials/phong.h"
#include "renderer/materials/ward.h"
#include "renderer/textures/texture.h"

namespace bdlc {
namespace {

TextureRef C(float v) { return MakeConstant(Color(v)); }

Vec3 Outgoing(float theta_deg) {
  float t = theta_deg * kPi / 180;
  return {std::sin(t), 0, std::cos(t)};
}

// ∫ Eval(wo, wi) dwi over the sphere (green channel), in spherical
// coordinates about `center` with θ' = π t³: nodes crowd toward the centre,
// where a sharp lobe is, and still reach every direction.
double Albedo(const Bsdf& bsdf, const Vec3& wo, const Vec3& center,
              Transport mode = Transport::kRadiance) {
  constexpr int kT = 6000, kPhi = 512;
  Frame f = Frame::FromNormal(center);
  BsdfContext ctx{Vec2(0.5f, 0.5f), mode};
  double sum = 0;
  for (int i = 0; i < kT; ++i) {
    double t = (i + 0.5) / kT, theta = kPi * t * t * t, dtheta = 3 * kPi * t * t / kT;
    double s = std::sin(theta), c = std::cos(theta);
    for (int j = 0; j < kPhi; ++j) {
      double phi = (j + 0.5) * 2 * kPi / kPhi;
      Vec3 wi = f.ToWorld(Vec3(float(s * std::cos(phi)), float(s * std::sin(phi)), float(c)));
      sum += double(bsdf.Eval(wo, wi, ctx).g) * s * dtheta;
    }
  }
  return sum * 2 * kPi / kPhi;
}

Vec3 Mirror(const Vec3& wo) { return {-wo.x, -wo.y, wo.z}; }

TEST(Albedo, LambertianIsItsReflectanceAtEveryAngle) {
  Diffuse d(C(0.7f));
  for (float theta : {0.f, 30.f, 60.f, 85.f})
    EXPECT_NEAR(Albedo(d, Outgoing(theta), Vec3(0, 0, 1)), 0.7, 0.7 * 2e-3) << theta;
}

TEST(Albedo, NormalisedPhongAtNormalIncidenceIsDiffusePlusSpecular) {
  // (n + 2) / 2π · cosⁿ α about the mirror direction integrates, with the
  // cosine, to exactly 1 when the mirror direction is the normal.
  for (float n : {10.f, 300.f, 1e4f}) {
    Phong p(C(0.2f), C(0.7f), n);
    EXPECT_NEAR(Albedo(p, Outgoing(0), Vec3(0, 0, 1)), 0.9, 0.9 * 5e-3) << n;
  }
}

TEST(Albedo, WardLobesCarryTheirSpecularReflectance) {
  // For small α the lobe is a normalised Gaussian in the half vector's
  // slope, and dωi = 4 (wo·h) dωh with wo·h ≈ cos θo. With cos θi ≈ cos θo
  // near the mirror direction, f · cos θi · 4 cos θo integrates to
  //   ρs · cos θo   for the original 1/sqrt(cos θi cos θo) (it loses light
  //                 away from the normal: a known defect of Ward 1992),
  //   ρs            for Dür's 1/(cos θi cos θo) and the balanced variant.
  // Within 3 % at α = 0.015 and 0.05; a normalisation off by a fifth fails.
  for (WardVariant v : {WardVariant::kWard, WardVariant::kWardDuer, WardVariant::kBalanced})
    for (float alpha : {0.015f, 0.05f})
      for (float theta : {0.f, 45.f}) {
        Ward w(C(0), C(0.5f), alpha, alpha, v);
        Vec3 wo = Outgoing(theta);
        double expected = v == WardVariant::kWard ? 0.5 * wo.z : 0.5;
        EXPECT_NEAR(Albedo(w, wo, Mirror(wo)), expected, expected * 0.03)
            << "variant " << int(v) << " alpha " << alpha << " theta " << theta;
      }
}

TEST(Albedo, SmoothMicrofacetConductorWithUnitFresnelReflectsAlmostAll) {
  // F = 1 (a perfect mirror's IOR): the albedo is the masking-shadowing
  // term's mean, above 0.97 for α = 0.05 away from grazing.
  ConductorIor mirror;
  mirror.perfect_mirror = true;
  for (MicrofacetType type : {MicrofacetType::kGGX, MicrofacetType::kBeckmann})
    for (float theta : {0.f, 45.f}) {
      RoughConductor c(Microfacet(type, 0.05f, 0.05f), mirror, C(1));
      Vec3 wo = Outgoing(theta);
      double a = Albedo(c, wo, Mirror(wo));
      EXPECT_GT(a, 0.97) << int(type) << " " << theta;
      EXPECT_LE(a, 1.001) << int(type) << " " << theta;
    }
}

TEST(Albedo, ReflectingSurfacesSeenFromBehindReflectNothing) {
  // Eval is 0 from behind, and so must Albedo be: a VPL or VPS made there
  // (with α = the front's albedo) carries no light and costs cuts.
  ConductorIor gold{{0.143f, 0.375f, 1.442f}, {3.983f, 2.386f, 1.603f}};
  std::vector<std::shared_ptr<Bsdf>> materials = {
      std::make_shared<Diffuse>(C(0.7f)), std::make_shared<Phong>(C(0.2f), C(0.7f), 30.f),
      std::make_shared<Ward>(C(0.1f), C(0.5f), 0.1f, 0.1f),
      std::make_shared<RoughConductor>(Microfacet(MicrofacetType::kGGX, 0.2f, 0.2f), gold, C(1))};
  for (const auto& m : materials) {
    Vec3 behind(0.3f, 0.1f, -0.9f);
    EXPECT_EQ(m->Albedo(Normalize(behind), {}).Max(), 0.f);
    EXPECT_EQ(Albedo(*m, Normalize(behind), Vec3(0, 0, 1)), 0.0);
    EXPECT_GT(m->Albedo(Vec3(0, 0, 1), {}).Max(), 0.f);
  }
}

// Fresnel reflectance of a smooth dielectric interface (unpolarised), from
// the outside at cos θ, relative index η: the textbook formulas.
double FresnelDielectric(double cos_i, double eta) {
  double sin_t2 = (1 - cos_i * cos_i) / (eta * eta);
  if (sin_t2 >= 1) return 1;
  double cos_t = std::sqrt(1 - sin_t2);
  double rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  double rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  return 0.5 * (rs * rs + rp * rp);
}

DielectricParams Glass() {
  DielectricParams p;
  p.eta = 1.5f;
  p.specular_reflectance = C(1);
  p.specular_transmittance = C(1);
  return p;
}

TEST(Albedo, RoughDielectricReflectsFresnelAndTransmitsTheRest) {
  // GGX α = 0.1, η = 1.5. Importance transport: R + T = 1 up to the
  // masking-shadowing loss (< 3 %). Radiance transport scales the
  // transmitted part by (η_o/η_i)²: at normal incidence from outside
  // F0 + (1 − F0) / η² = 0.4667.
  RoughDielectric d(Glass(), Microfacet(MicrofacetType::kGGX, 0.1f, 0.1f));
  for (float theta : {0.f, 45.f, 180.f}) {
    Vec3 wo = Outgoing(theta);
    double rt = Albedo(d, wo, Mirror(wo), Transport::kImportance);
    EXPECT_GT(rt, 0.97) << theta;
    EXPECT_LE(rt, 1.002) << theta;
  }
  double f0 = FresnelDielectric(1, 1.5);
  EXPECT_NEAR(Albedo(d, Outgoing(0), Vec3(0, 0, 1)), f0 + (1 - f0) / 2.25, 0.01 * 0.4667);
}

TEST(Albedo, SmoothDielectricSplitsByTheFresnelEquations) {
  // Delta lobes have no Eval to integrate: the mean sample weight over a
  // fine grid of the lobe choice is R + T, and the reflected share is F.
  Dielectric d(Glass());
  BsdfContext ctx{Vec2(0.5f, 0.5f), Transport::kImportance};
  for (float theta : {0.f, 30.f, 60.f, 80.f}) {
    Vec3 wo = Outgoing(theta);
    constexpr int kN = 10000;
    double total = 0, reflected = 0;
    for (int i = 0; i < kN; ++i) {
      auto s = d.Sample(wo, (i + 0.5f) / kN, Vec2(0.5f, 0.5f), ctx);
      ASSERT_TRUE(s.has_value());
      total += s->weight.g;
      if (s->wi.z > 0) reflected += s->weight.g;
    }
    EXPECT_NEAR(total / kN, 1, 1e-3) << theta;
    EXPECT_NEAR(reflected / kN, FresnelDielectric(wo.z, 1.5), 2e-3) << theta;
  }
}

}  // namespace
}  // namespace bdlc
