// The test ladder for every BSDF: sampling against the density (chi-square),
// the density's integral, consistency of Sample/Eval/Pdf, reciprocity,
// energy, and finite values at grazing and below-horizon directions.
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/core/rng.h"
#include "renderer/materials/conductor.h"
#include "renderer/materials/dielectric.h"
#include "renderer/materials/diffuse.h"
#include "renderer/materials/fresnel.h"
#include "renderer/materials/phong.h"
#include "renderer/materials/plastic.h"
#include "renderer/materials/twosided.h"
#include "renderer/materials/ward.h"
#include "renderer/sampling/warp.h"
#include "tests/support/bsdf_cases.h"
#include "tests/support/chi_square.h"

namespace bdlc {
namespace {

using test::BsdfCase;
using test::Cases;
TextureRef C(float v) { return MakeConstant(Color(v)); }
ConductorIor Gold() { return {{0.143119f, 0.374957f, 1.44248f}, {3.98316f, 2.38572f, 1.60322f}}; }

// Incident directions: near-normal, oblique, grazing; for transmissive
// BSDFs also from inside; for two-sided ones also from below.
std::vector<Vec3> Directions(const BsdfCase& c) {
  std::vector<Vec3> out;
  for (float cos_theta : {0.95f, 0.5f, 0.1f}) {
    float s = std::sqrt(1 - cos_theta * cos_theta);
    out.push_back(Vec3(s * 0.8f, s * 0.6f, cos_theta));
    if (c.transmits || c.name.rfind("TwoSided", 0) == 0)
      out.push_back(Vec3(s * 0.8f, s * 0.6f, -cos_theta));
  }
  return out;
}

class BsdfTest : public ::testing::TestWithParam<BsdfCase> {};

TEST_P(BsdfTest, SamplingMatchesPdfAndEval) {
  const BsdfCase& c = GetParam();
  std::shared_ptr<Bsdf> bsdf = c.make();
  BsdfContext ctx{{0.5f, 0.5f}, Transport::kRadiance};
  for (const Vec3& wo_raw : Directions(c)) {
    Vec3 wo = Normalize(wo_raw);
    SCOPED_TRACE("wo = " + fmt::format("{}", wo));
    // Lobe axis: the mirror direction (or straight refraction from inside).
    Vec3 axis = Vec3(-wo.x, -wo.y, wo.z);
    int mismatches = 0, nonfinite = 0;
    Sampler sampler(1234, 7, uint64_t(wo.z * 1e6f), 0);
    test::ChiSquareConfig config;
    config.axis = axis;
    config.scale = c.lobe_width;
    auto result = test::ChiSquareTest(
        config,
        [&](int, Vec3* w) {
          float ul = sampler.Next1D();
          Vec2 u = sampler.Next2D();
          std::optional<BsdfSample> s = bsdf->Sample(wo, ul, u, ctx);
          if (!s || s->delta) return false;
          if (!s->weight.IsFinite() || !std::isfinite(s->pdf)) ++nonfinite;
          // The sample's own pdf and weight must agree with Pdf() and Eval().
          float pdf = bsdf->Pdf(wo, s->wi, ctx);
          Color f = bsdf->Eval(wo, s->wi, ctx);
          if (std::abs(pdf - s->pdf) > 1e-3f * s->pdf + 1e-6f) ++mismatches;
          for (int k = 0; k < 3; ++k) {
            float expect = f[k] / s->pdf;
            if (std::abs(expect - s->weight[k]) > 1e-3f * std::abs(expect) + 1e-6f) ++mismatches;
          }
          *w = s->wi;
          return true;
        },
        [&](const Vec3& wi) { return double(bsdf->Pdf(wo, wi, ctx)); });
    EXPECT_EQ(nonfinite, 0);
    EXPECT_LE(mismatches, config.samples / 10000) << "Sample() disagrees with Pdf()/Eval()";
    // Šidák-style threshold for ~70 (case, direction) pairs at overall α = 1%.
    EXPECT_GT(result.p_value, 1e-4) << result.Describe();
    EXPECT_LE(result.pdf_integral, 1.0 + 2e-3) << result.Describe();
  }
}

TEST_P(BsdfTest, ReciprocalForReflection) {
  const BsdfCase& c = GetParam();
  std::shared_ptr<Bsdf> bsdf = c.make();
  BsdfContext ctx{{0.5f, 0.5f}, Transport::kRadiance};
  Sampler sampler(99, 1, 2, 3);
  int checked = 0;
  for (int i = 0; i < 20000; ++i) {
    Vec3 a = SquareToUniformHemisphere(sampler.Next2D());
    Vec3 b = SquareToUniformHemisphere(sampler.Next2D());
    if (a.z < 1e-3f || b.z < 1e-3f) continue;
    // f(a, b) = Eval(a, b) / cos(b) must equal f(b, a) = Eval(b, a) / cos(a).
    Color fab = bsdf->Eval(a, b, ctx) / b.z, fba = bsdf->Eval(b, a, ctx) / a.z;
    for (int k = 0; k < 3; ++k)
      ASSERT_NEAR(fab[k], fba[k], 1e-3f * std::max(fab[k], fba[k]) + 1e-7f)
          << "a=" << fmt::format("{}", a) << " b=" << fmt::format("{}", b);
    ++checked;
  }
  EXPECT_GT(checked, 19000);
}

TEST_P(BsdfTest, FiniteAtGrazingAndBelowHorizon) {
  const BsdfCase& c = GetParam();
  std::shared_ptr<Bsdf> bsdf = c.make();
  BsdfContext ctx{{0.5f, 0.5f}, Transport::kRadiance};
  const Vec3 dirs[] = {{1, 0, 0},        {0, 1, 0},         {0.6f, 0.8f, 0},   {0, 0, 1},
                       {0, 0, -1},       {0.8f, 0, -0.6f},  {1, 0, 1e-7f},     {1, 0, -1e-7f},
                       {0.6f, 0, 0.8f},  {-0.6f, 0, 0.8f},  {0, 0.6f, -0.8f},  {1e-8f, 0, 1}};
  Sampler sampler(5, 5, 5, 5);
  for (const Vec3& wo_raw : dirs) {
    Vec3 wo = Normalize(wo_raw);
    for (const Vec3& wi_raw : dirs) {
      Vec3 wi = Normalize(wi_raw);
      Color f = bsdf->Eval(wo, wi, ctx);
      float pdf = bsdf->Pdf(wo, wi, ctx);
      EXPECT_TRUE(f.IsFinite() && f.r >= 0 && f.g >= 0 && f.b >= 0)
          << fmt::format("Eval({}, {}) = {}", wo, wi, f);
      EXPECT_TRUE(std::isfinite(pdf) && pdf >= 0) << fmt::format("Pdf({}, {}) = {}", wo, wi, pdf);
    }
    for (int i = 0; i < 1000; ++i) {
      float ul = sampler.Next1D();
      auto s = bsdf->Sample(wo, ul, sampler.Next2D(), ctx);
      if (!s) continue;
      EXPECT_TRUE(s->weight.IsFinite() && std::isfinite(s->pdf) && s->pdf > 0 && IsFinite(s->wi))
          << fmt::format("Sample({}) -> wi {} weight {} pdf {}", wo, s->wi, s->weight, s->pdf);
    }
  }
}

TEST_P(BsdfTest, NeverGainsEnergy) {
  const BsdfCase& c = GetParam();
  std::shared_ptr<Bsdf> bsdf = c.make();
  // Importance transport: the plain albedo, without the 1/η² radiance scaling.
  BsdfContext ctx{{0.5f, 0.5f}, Transport::kImportance};
  for (const Vec3& wo_raw : Directions(c)) {
    Vec3 wo = Normalize(wo_raw);
    Sampler sampler(42, 3, uint64_t(wo.z * 1e6f), 1);
    constexpr int kN = 200000;
    double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0};
    for (int i = 0; i < kN; ++i) {
      float ul = sampler.Next1D();
      auto s = bsdf->Sample(wo, ul, sampler.Next2D(), ctx);
      if (!s) continue;
      for (int k = 0; k < 3; ++k) {
        sum[k] += s->weight[k];
        sum2[k] += double(s->weight[k]) * s->weight[k];
      }
    }
    for (int k = 0; k < 3; ++k) {
      double mean = sum[k] / kN, sd = std::sqrt(std::max(0.0, sum2[k] / kN - mean * mean) / kN);
      EXPECT_LE(mean, 1.0 + 4 * sd + 1e-3)
          << fmt::format("wo {}, channel {}: albedo {} ± {}", wo, k, mean, sd);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Materials, BsdfTest, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return info.param.name; });

// ---------------------------------------------------------------------------
// Closed forms and delta lobes.

TEST(Diffuse, EvalIsAlbedoOverPiTimesCosine) {
  Diffuse d(C(0.6f));
  Vec3 wo(0, 0, 1), wi = Normalize(Vec3(1, 0, 1));
  Color f = d.Eval(wo, wi, {});
  EXPECT_NEAR(f.r, 0.6f / kPi * wi.z, 1e-6f);
  EXPECT_TRUE(d.Eval(wo, Vec3(0, 0, -1), {}).IsBlack());  // one-sided
  EXPECT_TRUE(d.Eval(Vec3(0, 0, -1), wi, {}).IsBlack());
}

TEST(Fresnel, DielectricLimits) {
  EXPECT_NEAR(FresnelDielectric(1, 1.5f), 0.04f, 1e-4f);   // normal incidence ((n-1)/(n+1))²
  EXPECT_NEAR(FresnelDielectric(-1, 1.5f), 0.04f, 1e-4f);  // same from inside
  EXPECT_NEAR(FresnelDielectric(1e-6f, 1.5f), 1.f, 1e-3f);  // grazing
  float cos_t;
  EXPECT_EQ(FresnelDielectric(-0.3f, 1.5f, &cos_t), 1.f);  // total internal reflection
  EXPECT_EQ(cos_t, 0.f);
  // Energy: reflected + transmitted (with cosine ratio) = 1 is implied by
  // FresnelDiffuseReflectance's reciprocity: (1 - Fdr(η)) = η² (1 - Fdr(1/η)).
  float eta = 1.5f;
  EXPECT_NEAR(1 - FresnelDiffuseReflectance(eta),
              eta * eta * (1 - FresnelDiffuseReflectance(1 / eta)), 2e-3f);
}

TEST(Fresnel, ConductorMatchesDielectricWhenKIsZero) {
  for (float c : {1.f, 0.7f, 0.2f, 0.01f}) {
    Color fc = FresnelConductor(c, Color(1.5f), Color(0.f));
    EXPECT_NEAR(fc.r, FresnelDielectric(c, 1.5f), 1e-4f) << "cos " << c;
  }
  EXPECT_NEAR(FresnelConductor(0, Color(0.2f), Color(3.9f)).g, 1.f, 1e-5f);
}

TEST(Conductor, MirrorsAndWeightsByFresnel) {
  Conductor c(Gold(), C(1));
  Vec3 wo = Normalize(Vec3(0.3f, -0.2f, 0.9f));
  auto s = c.Sample(wo, 0.5f, {0.5f, 0.5f}, {});
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->delta);
  EXPECT_NEAR(s->wi.x, -wo.x, 1e-6f);
  EXPECT_NEAR(s->wi.z, wo.z, 1e-6f);
  Color f = FresnelConductor(wo.z, Gold().eta, Gold().k);
  EXPECT_NEAR(s->weight.b, f.b, 1e-6f);
  EXPECT_TRUE(c.Eval(wo, s->wi, {}).IsBlack());  // delta lobes are not in Eval
}

TEST(Dielectric, ChoosesReflectionWithFresnelProbabilityAndObeysSnell) {
  DielectricParams p{1.5f, C(1), C(1)};
  Dielectric d(p);
  Vec3 wo = Normalize(Vec3(0.5f, 0, 0.8f));
  float F = FresnelDielectric(wo.z, 1.5f);
  auto r = d.Sample(wo, F * 0.5f, {}, {});
  auto t = d.Sample(wo, F + (1 - F) * 0.5f, {}, {Vec2(), Transport::kRadiance});
  ASSERT_TRUE(r && t);
  EXPECT_NEAR(r->pdf, F, 1e-6f);
  EXPECT_NEAR(t->pdf, 1 - F, 1e-6f);
  EXPECT_GT(r->wi.z, 0);
  EXPECT_LT(t->wi.z, 0);
  float sin_i = std::sqrt(1 - wo.z * wo.z), sin_t = std::sqrt(1 - t->wi.z * t->wi.z);
  EXPECT_NEAR(sin_i, 1.5f * sin_t, 1e-5f);
  EXPECT_NEAR(t->weight.r, 1 / (1.5f * 1.5f), 1e-5f);  // radiance compressed entering glass
  EXPECT_NEAR(t->eta, 1.5f, 1e-6f);
  auto ti = d.Sample(wo, F + (1 - F) * 0.5f, {}, {Vec2(), Transport::kImportance});
  EXPECT_NEAR(ti->weight.r, 1.f, 1e-6f);
}

TEST(ThinDielectric, ReflectancePlusTransmittanceIsOne) {
  ThinDielectric d(DielectricParams{1.5f, C(1), C(1)});
  Vec3 wo = Normalize(Vec3(0.2f, 0.1f, 0.7f));
  auto r = d.Sample(wo, 0.f, {}, {});
  auto t = d.Sample(wo, 0.999f, {}, {});
  ASSERT_TRUE(r && t);
  EXPECT_NEAR(r->pdf + t->pdf, 1.f, 1e-6f);
  EXPECT_NEAR(t->wi.x, -wo.x, 1e-7f);  // no bending through a thin slab
  EXPECT_NEAR(t->wi.z, -wo.z, 1e-7f);
}

TEST(Plastic, SmoothPlasticConservesEnergyExactly) {
  // With white diffuse base and white coat, reflected = F, diffuse = 1 - F:
  // the albedo integrates to 1 for the linear (non-"nonlinear") model.
  PlasticParams p{C(1), C(1), 1.5f, false};
  Plastic plastic(p, std::nullopt);
  Vec3 wo = Normalize(Vec3(0.3f, 0, 0.9f));
  constexpr int kN = 400000;
  Sampler s(1, 2, 3, 4);
  double diffuse = 0;
  for (int i = 0; i < kN; ++i) {
    Vec3 wi = SquareToCosineHemisphere(s.Next2D());
    diffuse += plastic.Eval(wo, wi, {}).r / CosineHemispherePdf(wi);
  }
  diffuse /= kN;
  float F = FresnelDielectric(wo.z, 1.5f);
  EXPECT_NEAR(diffuse + F, 1.0, 5e-3);
}

}  // namespace
}  // namespace bdlc
