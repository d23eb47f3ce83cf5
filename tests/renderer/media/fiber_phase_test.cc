// The Gaussian fiber microflake phase function (MEDIA.md §3–§5): N and σ
// against the golden values, the table against the exact integral and
// that against brute-force quadrature over the sphere, normalisation,
// reciprocity of σ·f, sampling (pdf = eval, chi-square), the maxima of M,
// and bounds over cones.
#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "renderer/core/frame.h"
#include "renderer/core/rng.h"
#include "renderer/media/fiber_phase.h"
#include "renderer/sampling/warp.h"
#include "tests/support/chi_square.h"

namespace bdlc {
namespace {

// The fiber axis at `degrees` from wo, in the plane of wo and x.
PhaseContext AtAngle(const Vec3& wo, float degrees) {
  Frame f = Frame::FromNormal(wo);
  float a = degrees * kPi / 180;
  return {Normalize(f.ToWorld(Vec3(std::sin(a), 0, std::cos(a))))};
}

const Vec3 kWo = Normalize(Vec3(0.2f, 0.4f, 0.9f));

TEST(FiberPhase, NormalisationAndProjectedAreaMatchTheGoldenValues) {
  FiberPhase f10(0.1f), f05(0.05f);
  EXPECT_NEAR(f10.N(), 0.6349364, 2e-7);
  EXPECT_NEAR(f05.N(), 1.2698727, 2e-7);
  const double c[] = {0, 0.5, 0.9, 1};
  const double golden10[] = {0.6334122, 0.5494851, 0.2821795, 0.0797885};
  const double golden05[] = {0.6358225, 0.5508691, 0.2786370, 0.0398942};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(f10.SigmaExact(c[i]), golden10[i], 1e-6) << "γ 0.1, |cos| " << c[i];
    EXPECT_NEAR(f05.SigmaExact(c[i]), golden05[i], 1e-6) << "γ 0.05, |cos| " << c[i];
    EXPECT_NEAR(f10.Sigma(float(c[i])), golden10[i], 1e-5 * golden10[i]) << "table, γ 0.1";
    EXPECT_NEAR(f05.Sigma(float(c[i])), golden05[i], 1e-5 * golden05[i]) << "table, γ 0.05";
  }
  // Along the axis in closed form: 4πNγ²(1 − e^{−1/(2γ²)}).
  for (float g : {0.02f, 0.3f, 1.f, 4.f}) {
    FiberPhase f(g);
    double expect = 4 * M_PI * f.N() * g * g * (1 - std::exp(-1 / (2.0 * g * g)));
    EXPECT_NEAR(f.SigmaExact(1), expect, 1e-6 * expect) << "γ " << g;
  }
}

TEST(FiberPhase, TheTableFollowsTheIntegralWhichFollowsTheSphere) {
  for (float g : {0.01f, 0.05f, 0.3f, 2.f}) {
    FiberPhase f(g);
    Sampler s(3, 3, uint64_t(g * 1000), 0);
    for (int i = 0; i < 200; ++i) {
      float c = i < 20 ? 1 - 0.001f * i : s.Next1D();
      double exact = f.SigmaExact(c);
      EXPECT_NEAR(f.Sigma(c), exact, 1e-4 * exact + 1e-7) << "γ " << g << " |cos| " << c;
    }
  }
  // The ring integral behind SigmaExact against ∫|ω·m| D(m) dm over the
  // sphere by midpoint quadrature in (m·t, φ), and ∫D = 1.
  FiberPhase f(0.2f);
  for (double c : {0.0, 0.3, 0.8, 0.99}) {
    Vec3 w(float(std::sqrt(1 - c * c)), 0, float(c));
    double sum = 0, mass = 0;
    const int nu = 4000, nphi = 2000;
    for (int i = 0; i < nu; ++i) {
      double u = -1 + (i + 0.5) * 2.0 / nu, r = std::sqrt(1 - u * u);
      double d = f.D(float(u));
      for (int j = 0; j < nphi; ++j) {
        double phi = (j + 0.5) * 2 * M_PI / nphi;
        sum += d * std::abs(w.x * r * std::cos(phi) + w.z * u);
        mass += d;
      }
    }
    double da = (2.0 / nu) * (2 * M_PI / nphi);
    EXPECT_NEAR(mass * da, 1, 1e-4);
    EXPECT_NEAR(sum * da, f.SigmaExact(c), 2e-4) << "|cos| " << c;
  }
}

TEST(FiberPhase, TheMaximaOfMMatchMediaMd) {
  // M_max = N/(2σ(ω)): across the fiber and along it (MEDIA.md §4).
  const float g[] = {0.05f, 0.08f, 0.1f, 0.2f};
  const float across[] = {0.999f, 0.625f, 0.501f, 0.255f}, along[] = {15.9f, 6.22f, 3.98f, 0.995f};
  for (int i = 0; i < 4; ++i) {
    FiberPhase f(g[i]);
    EXPECT_NEAR(f.N() / (2 * f.SigmaAcross()), across[i], 0.002f) << "γ " << g[i];
    EXPECT_NEAR(f.N() / (2 * f.SigmaAlong()), along[i], 0.01f * along[i]) << "γ " << g[i];
  }
}

struct Config {
  float gamma, degrees;
};
class FiberLadder : public ::testing::TestWithParam<Config> {};

TEST_P(FiberLadder, NormalisedReciprocalSampledExactlyAndBounded) {
  const Config c = GetParam();
  FiberPhase f(c.gamma);
  PhaseContext ctx = AtAngle(kWo, c.degrees);
  // ∫ f dwi = 1 by quadrature about the fiber axis, where the ring of wi
  // around t is resolved in θ.
  {
    Frame t = Frame::FromNormal(ctx.fiber);
    const int nt = 6000, nphi = 1200;
    double sum = 0;
    for (int i = 0; i < nt; ++i) {
      double th = (i + 0.5) * M_PI / nt;
      for (int j = 0; j < nphi; ++j) {
        double phi = (j + 0.5) * 2 * M_PI / nphi;
        Vec3 wi = t.ToWorld(Vec3(float(std::sin(th) * std::cos(phi)), float(std::sin(th) * std::sin(phi)),
                                 float(std::cos(th))));
        sum += f.Eval(kWo, wi, ctx) * std::sin(th);
      }
    }
    EXPECT_NEAR(sum * (M_PI / nt) * (2 * M_PI / nphi), 1, 2e-3) << "∫ f dwi";
  }
  // σ(wo) f(wo, wi) = σ(wi) f(wi, wo).
  Sampler s(4, 4, uint64_t(c.gamma * 1000 + c.degrees), 0);
  for (int i = 0; i < 500; ++i) {
    Vec3 a = SquareToUniformSphere(s.Next2D()), b = SquareToUniformSphere(s.Next2D());
    double lhs = f.Sigma(std::abs(Dot(a, ctx.fiber))) * f.Eval(a, b, ctx);
    double rhs = f.Sigma(std::abs(Dot(b, ctx.fiber))) * f.Eval(b, a, ctx);
    EXPECT_NEAR(lhs, rhs, 1e-5 * std::max(lhs, rhs) + 1e-9);
  }
  // Sampling: pdf = eval, and the directions follow it.
  int mismatches = 0;
  test::ChiSquareConfig cfg;
  cfg.axis = ctx.fiber;
  cfg.scale = std::max(0.02f, c.gamma);
  cfg.samples = 200000;
  cfg.sub = 24;  // the ring of wi about t is narrow: integrate the bins finely
  auto result = test::ChiSquareTest(
      cfg,
      [&](int, Vec3* w) {
        std::optional<PhaseSample> ps = f.Sample(kWo, s.Next2D(), ctx);
        if (!ps) return false;
        if (std::abs(ps->pdf - f.Pdf(kWo, ps->wi, ctx)) > 1e-4f * ps->pdf || ps->weight != 1) ++mismatches;
        *w = ps->wi;
        return true;
      },
      [&](const Vec3& wi) { return double(f.Pdf(kWo, wi, ctx)); });
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(result.p_value, 1e-3) << result.Describe();
  EXPECT_LT(result.failure_fraction, 1e-3) << result.Describe();
  // Bounds: no value above MaxEval, nor above its cone's bound.
  int violations = 0;
  for (int k = 0; k < 200; ++k) {
    Vec3 axis = SquareToUniformSphere(s.Next2D());
    float half = std::vector<float>{1e-3f, 0.02f, 0.1f, 0.4f, 1.2f}[k % 5];
    float bound = f.MaxEvalOverCone(kWo, Cone::FromAngle(axis, half), ctx);
    Frame fr = Frame::FromNormal(axis);
    for (int i = 0; i < 500; ++i) {
      Vec3 w = Normalize(fr.ToWorld(SquareToUniformCone(s.Next2D(), std::cos(half))));
      float v = f.Eval(kWo, w, ctx);
      if ((v > bound || v > f.MaxEval()) && ++violations < 5)
        ADD_FAILURE() << fmt::format("axis {} half {}: f({}) = {} > bound {}", axis, half, w, v, bound);
    }
  }
  EXPECT_EQ(violations, 0);
}

INSTANTIATE_TEST_SUITE_P(Media, FiberLadder,
                         ::testing::Values(Config{0.05f, 0}, Config{0.05f, 45}, Config{0.05f, 85},
                                           Config{0.1f, 90}, Config{0.1f, 45}, Config{0.3f, 0},
                                           Config{0.3f, 85}),
                         [](const auto& info) {
                           return fmt::format("Gamma{}At{}", int(info.param.gamma * 100),
                                              int(info.param.degrees));
                         });

}  // namespace
}  // namespace bdlc
