// The test ladder for every phase function (MEDIA.md §5.4): closed form,
// normalisation by quadrature of Eval (independent of sampling), symmetry,
// Sample against Pdf and Eval, chi-square of the sampled directions, the
// mean cosine, and bounds over cones never below a value.
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "renderer/core/frame.h"
#include "renderer/core/rng.h"
#include "renderer/media/henyey_greenstein.h"
#include "renderer/media/isotropic_phase.h"
#include "renderer/sampling/warp.h"
#include "tests/support/chi_square.h"

namespace bdlc {
namespace {

struct PhaseCase {
  std::string name;
  std::function<std::unique_ptr<PhaseFunction>()> make;
  float g;           // mean cosine
  float lobe_width;  // angular width of the peak, radians
};

void PrintTo(const PhaseCase& c, std::ostream* os) { *os << c.name; }

std::vector<PhaseCase> Cases() {
  std::vector<PhaseCase> out = {
      {"Isotropic", [] { return std::make_unique<IsotropicPhase>(); }, 0, 1}};
  for (float g : {-0.99f, -0.9f, -0.3f, 0.f, 0.3f, 0.9f, 0.99f}) {
    std::string name = fmt::format("HG{}{}", g < 0 ? "Minus" : "", int(std::round(std::abs(g) * 100)));
    out.push_back({name, [g] { return std::make_unique<HenyeyGreenstein>(g); }, g,
                   std::max(0.005f, 1 - std::abs(g))});
  }
  return out;
}

// The textbook form in double precision, with both directions outward.
double HgReference(double g, const Vec3& wo, const Vec3& wi) {
  double c = double(wo.x) * wi.x + double(wo.y) * wi.y + double(wo.z) * wi.z;
  return (1 - g * g) / (4 * M_PI * std::pow(1 + g * g + 2 * g * c, 1.5));
}

const Vec3 kWo = Normalize(Vec3(0.3f, -0.5f, 0.81f));
const PhaseContext ctx{};

class PhaseTest : public ::testing::TestWithParam<PhaseCase> {};

TEST_P(PhaseTest, MatchesTheClosedForm) {
  auto phase = GetParam().make();
  Sampler s(5, 1, 2, 3);
  for (int i = 0; i < 1000; ++i) {
    Vec3 wo = SquareToUniformSphere(s.Next2D()), wi = SquareToUniformSphere(s.Next2D());
    double expect = HgReference(GetParam().g, wo, wi);
    EXPECT_NEAR(phase->Eval(wo, wi, ctx), expect, 2e-5 * expect) << fmt::format("{} {}", wo, wi);
    EXPECT_EQ(phase->Eval(wo, wi, ctx), phase->Pdf(wo, wi, ctx));
  }
}

TEST_P(PhaseTest, IntegratesToOneAndIsSymmetric) {
  auto phase = GetParam().make();
  // Midpoint rule in (cos θ, φ) about z; the peak (at ∓wo) is off the poles.
  const int n_mu = 4000, n_phi = 4000;
  double sum = 0;
  for (int i = 0; i < n_mu; ++i) {
    double mu = -1 + (i + 0.5) * 2.0 / n_mu, st = std::sqrt(1 - mu * mu);
    for (int j = 0; j < n_phi; ++j) {
      double phi = (j + 0.5) * 2 * M_PI / n_phi;
      Vec3 wi(float(st * std::cos(phi)), float(st * std::sin(phi)), float(mu));
      sum += phase->Eval(kWo, wi, ctx);
    }
  }
  double integral = sum * (2.0 / n_mu) * (2 * M_PI / n_phi);
  EXPECT_NEAR(integral, 1.0, 1e-3);
  Sampler s(6, 1, 2, 3);
  for (int i = 0; i < 1000; ++i) {
    Vec3 a = SquareToUniformSphere(s.Next2D()), b = SquareToUniformSphere(s.Next2D());
    EXPECT_FLOAT_EQ(phase->Eval(a, b, ctx), phase->Eval(b, a, ctx));
  }
}

TEST_P(PhaseTest, SamplingMatchesPdfAndEval) {
  const PhaseCase& c = GetParam();
  auto phase = c.make();
  Sampler sampler(1234, 7, 11, 0);
  int mismatches = 0;
  double sum_cos = 0;
  int n = 0;
  test::ChiSquareConfig config;
  // Bins about the peak: −wo forward, wo backward.
  config.axis = c.g >= 0 ? -kWo : kWo;
  config.scale = c.lobe_width;
  auto result = test::ChiSquareTest(
      config,
      [&](int, Vec3* w) {
        std::optional<PhaseSample> ps = phase->Sample(kWo, sampler.Next2D(), ctx);
        if (!ps) return false;
        float pdf = phase->Pdf(kWo, ps->wi, ctx);
        if (std::abs(pdf - ps->pdf) > 1e-4f * pdf) ++mismatches;
        if (std::abs(phase->Eval(kWo, ps->wi, ctx) / ps->pdf - ps->weight) > 1e-4f) ++mismatches;
        if (std::abs(Length(ps->wi) - 1) > 1e-5f) ++mismatches;
        sum_cos += -Dot(kWo, ps->wi);  // cos θs
        ++n;
        *w = ps->wi;
        return true;
      },
      [&](const Vec3& wi) { return double(phase->Pdf(kWo, wi, ctx)); });
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(result.p_value, 1e-3) << result.Describe();
  EXPECT_NEAR(result.pdf_integral, 1.0, 2e-3) << result.Describe();
  EXPECT_EQ(n, config.samples) << "every sample carries energy";
  // E[cos θs] = g; the standard error is below 0.0016 at 4·10⁵ samples.
  EXPECT_NEAR(sum_cos / n, c.g, 0.007);
}

TEST_P(PhaseTest, NoValueExceedsItsBounds) {
  auto phase = GetParam().make();
  Sampler s(77, 1, 2, 3);
  const float kHalves[] = {1e-4f, 1e-3f, 0.01f, 0.05f, 0.2f, 0.6f, 1.5f, 3.f};
  int violations = 0;
  for (int config = 0; config < 400; ++config) {
    Vec3 fixed = SquareToUniformSphere(s.Next2D());
    Vec3 peak = GetParam().g >= 0 ? -fixed : fixed;
    Vec3 axis = SquareToUniformSphere(s.Next2D());
    if (config % 2) {
      // Near the peak, a few lobe widths off.
      Frame f = Frame::FromNormal(peak);
      float off = GetParam().lobe_width * 4 * s.Next1D(), phi = 2 * kPi * s.Next1D();
      axis = Normalize(f.ToWorld(
          Vec3(std::sin(off) * std::cos(phi), std::sin(off) * std::sin(phi), std::cos(off))));
    }
    float half = kHalves[config % 8];
    float bound = phase->MaxEvalOverCone(fixed, Cone::FromAngle(axis, half), ctx);
    ASSERT_TRUE(std::isfinite(bound));
    EXPECT_LE(bound, phase->MaxEval());
    Frame f = Frame::FromNormal(axis);
    for (int i = 0; i < 2000; ++i) {
      Vec3 local = i < 1700 ? SquareToUniformCone(s.Next2D(), std::cos(half))
                            : SquareToUniformCone(Vec2(1.f, s.Next1D()), std::cos(half));
      Vec3 w = Normalize(f.ToWorld(local));
      float v = std::max(phase->Eval(fixed, w, ctx), phase->Eval(w, fixed, ctx));
      if (v > bound && ++violations < 5)
        ADD_FAILURE() << fmt::format("fixed {} axis {} half {}: Eval({}) = {} > bound {}", fixed,
                                     axis, half, w, v, bound);
      if (v > phase->MaxEval() && ++violations < 5) ADD_FAILURE() << "above MaxEval";
    }
    // Tight for a tiny cone about its axis: the bound is the value near it.
    if (half <= 1e-4f) {
      float at_axis = phase->Eval(fixed, axis, ctx);
      EXPECT_LE(bound, at_axis * 1.01f + 1e-6f) << fmt::format("fixed {} axis {}", fixed, axis);
    }
  }
  EXPECT_EQ(violations, 0);
}

INSTANTIATE_TEST_SUITE_P(Media, PhaseTest, ::testing::ValuesIn(Cases()),
                         [](const auto& info) { return info.param.name; });

TEST(HenyeyGreenstein, GoldenValuesAndForwardMass) {
  // At the peak (wi = −wo): (1 + g)/(4π(1 − g)²); g = 0.5 → 0.4774648.
  HenyeyGreenstein hg(0.5f);
  EXPECT_NEAR(hg.Eval(kWo, -kWo), 0.4774648, 1e-6);
  // Backward (wi = wo): 0.75/(4π·2.25^{3/2}).
  EXPECT_NEAR(hg.Eval(kWo, kWo), 0.01768388, 1e-7);
  EXPECT_NEAR(hg.MaxEval(), 0.4774648, 1e-6);
  // MEDIA.md: the maximum reaches 100 at |g| = 0.9605.
  EXPECT_NEAR(HenyeyGreenstein(0.9605f).MaxEval(), 100, 0.5);
  // ≥ 90 % of g = 0.95's samples go forward (pbrt-v4 media_test).
  HenyeyGreenstein sharp(0.95f);
  Sampler s(9, 1, 2, 3);
  int forward = 0;
  for (int i = 0; i < 100000; ++i)
    forward += Dot(sharp.Sample(kWo, s.Next2D(), {})->wi, -kWo) > 0;
  EXPECT_GE(forward, 90000);
}

}  // namespace
}  // namespace bdlc
