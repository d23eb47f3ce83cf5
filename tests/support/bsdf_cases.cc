#include "tests/support/bsdf_cases.h"

#include "renderer/materials/conductor.h"
#include "renderer/materials/dielectric.h"
#include "renderer/materials/diffuse.h"
#include "renderer/materials/phong.h"
#include "renderer/materials/plastic.h"
#include "renderer/materials/twosided.h"
#include "renderer/materials/ward.h"

namespace bdlc::test {
namespace {

TextureRef C(float v) { return MakeConstant(Color(v)); }
TextureRef C(float r, float g, float b) { return MakeConstant(Color(r, g, b)); }

ConductorIor Gold() { return {{0.143119f, 0.374957f, 1.44248f}, {3.98316f, 2.38572f, 1.60322f}}; }

}  // namespace

std::vector<BsdfCase> Cases() {
  using MT = MicrofacetType;
  auto plastic = [](float eta, bool nonlinear) {
    PlasticParams p;
    p.diffuse = C(0.5f, 0.3f, 0.2f);
    p.specular = C(1);
    p.eta = eta;
    p.nonlinear = nonlinear;
    return p;
  };
  auto glass = [](float eta) {
    DielectricParams p;
    p.eta = eta;
    p.specular_reflectance = C(1);
    p.specular_transmittance = C(1);
    return p;
  };
  return {
      {"Diffuse", [] { return std::make_shared<Diffuse>(C(0.7f)); }, 3.f},
      {"Phong10", [] { return std::make_shared<Phong>(C(0.3f), C(0.6f), 10.f); }, 0.4f},
      {"Phong1e4", [] { return std::make_shared<Phong>(C(0.1f), C(0.8f), 1e4f); }, 0.014f},
      {"WardBalanced03",
       [] { return std::make_shared<Ward>(C(0.2f), C(0.5f), 0.3f, 0.3f, WardVariant::kBalanced); },
       0.6f},
      // Exponent and roughness from textures, read at the cases' uv
      // (0.5, 0.5) as 10 and (0.05, 0.3); the other squares hold other values.
      {"PhongTexturedExponent",
       [] {
         auto n = std::make_shared<CheckerboardTexture>(Color(10), Color(1000), Vec2(1, 1), Vec2(0, 0));
         return std::make_shared<Phong>(C(0.3f), C(0.6f), n);
       },
       0.4f},
      {"WardTexturedAnisotropic",
       [] {
         auto au = std::make_shared<CheckerboardTexture>(Color(0.05f), Color(0.01f), Vec2(1, 1), Vec2(0, 0));
         auto av = std::make_shared<CheckerboardTexture>(Color(0.3f), Color(0.02f), Vec2(1, 1), Vec2(0, 0));
         return std::make_shared<Ward>(C(0.1f), C(0.6f), au, av, WardVariant::kWardDuer);
       },
       0.3f},
      {"WardPaperBall",
       [] { return std::make_shared<Ward>(C(0.03f), C(0.22f), 0.015f, 0.015f); }, 0.03f},
      {"Ward0005",
       [] { return std::make_shared<Ward>(C(0.05f), C(0.5f), 0.005f, 0.005f, WardVariant::kWard); },
       0.01f},
      {"WardAnisotropicDuer",
       [] {
         return std::make_shared<Ward>(C(0.1f), C(0.6f), 0.05f, 0.3f, WardVariant::kWardDuer);
       },
       0.2f},
      {"RoughConductorGGX05",
       [] { return std::make_shared<RoughConductor>(Microfacet(MT::kGGX, 0.5f, 0.5f), Gold(), C(1)); },
       1.f},
      {"RoughConductorGGX0001",
       [] {
         return std::make_shared<RoughConductor>(Microfacet(MT::kGGX, 0.001f, 0.001f), Gold(), C(1));
       },
       0.002f},
      {"RoughConductorBeckmann03",
       [] {
         return std::make_shared<RoughConductor>(Microfacet(MT::kBeckmann, 0.3f, 0.3f), Gold(), C(1));
       },
       0.6f},
      {"RoughConductorBeckmann001",
       [] {
         return std::make_shared<RoughConductor>(Microfacet(MT::kBeckmann, 0.01f, 0.01f), Gold(),
                                                 C(1));
       },
       0.02f},
      // Roughness from a texture: 0.3 at the cases' uv (0.5, 0.5), 0.05 on
      // the other squares (Roughness reads it at the context's point).
      {"RoughConductorBeckmannTexturedRoughness",
       [] {
         auto alpha = std::make_shared<CheckerboardTexture>(Color(0.3f), Color(0.05f), Vec2(1, 1), Vec2(0, 0));
         return std::make_shared<RoughConductor>(Roughness(MT::kBeckmann, alpha, alpha), Gold(), C(1));
       },
       0.6f},
      {"RoughConductorGGXAnisotropic",
       [] {
         return std::make_shared<RoughConductor>(Microfacet(MT::kGGX, 0.05f, 0.4f), Gold(), C(1));
       },
       0.3f},
      {"RoughConductorBeckmannAnisotropic",
       [] {
         return std::make_shared<RoughConductor>(Microfacet(MT::kBeckmann, 0.4f, 0.05f), Gold(),
                                                 C(1));
       },
       0.3f},
      {"SmoothPlasticDiffusePart",
       [plastic] { return std::make_shared<Plastic>(plastic(1.5f, false), std::nullopt); }, 3.f},
      {"RoughPlasticGGX02",
       [plastic] {
         return std::make_shared<Plastic>(plastic(1.5f, true), Microfacet(MT::kGGX, 0.2f, 0.2f));
       },
       0.4f},
      {"RoughPlasticBeckmann005",
       [plastic] {
         return std::make_shared<Plastic>(plastic(1.9f, false),
                                          Microfacet(MT::kBeckmann, 0.05f, 0.05f));
       },
       0.1f},
      {"RoughDielectricGGX03",
       [glass] { return std::make_shared<RoughDielectric>(glass(1.5f), Microfacet(MT::kGGX, 0.3f, 0.3f)); },
       1.f, true},
      {"RoughDielectricBeckmann01",
       [glass] {
         return std::make_shared<RoughDielectric>(glass(1.33f), Microfacet(MT::kBeckmann, 0.1f, 0.1f));
       },
       0.5f, true},
      {"TwoSidedWard",
       [] {
         auto w = std::make_shared<Ward>(C(0.2f), C(0.4f), 0.1f, 0.1f);
         return std::make_shared<TwoSided>(w, w);
       },
       0.3f},
  };
}


}  // namespace bdlc::test
