// The SGGX microflake phase function (MEDIA.md §3, §5.4): S = I is
// isotropic, D's projected-area normalisation, ∫ f = 1, reciprocity of
// σ·f, exact visible-normal sampling (chi-square), the fiber's maxima,
// and bounds over cones — for fibers, surface-like and random S.
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "renderer/core/frame.h"
#include "renderer/core/rng.h"
#include "renderer/media/sggx_phase.h"
#include "renderer/sampling/warp.h"
#include "tests/support/chi_square.h"

namespace bdlc {
namespace {

const Vec3 kWo = Normalize(Vec3(0.3f, -0.2f, 0.93f));
const Vec3 kAxis = Normalize(Vec3(0.6f, 0.7f, 0.2f));

struct Case {
  std::string name;
  PhaseContext ctx;
  Vec3 quadrature_axis;  // where the lobe's structure lies
};

Case Make(const std::string& name, int kind, float r) {
  Case c{name, {}, kAxis};
  if (kind == 0) SggxPhase::Fiber(kAxis, r, c.ctx.sggx);
  if (kind == 1) SggxPhase::Surface(kAxis, r, c.ctx.sggx);
  if (kind == 2) {
    // R diag(λ) Rᵀ with λ = (1, 0.5, 0.25) in a rotated frame.
    Frame f = Frame::FromNormal(kAxis);
    const float l[3] = {1, 0.5f, 0.25f};
    const Vec3 e[3] = {f.s, f.t, f.n};
    float* s = c.ctx.sggx;
    for (int k = 0; k < 6; ++k) s[k] = 0;
    for (int i = 0; i < 3; ++i) {
      s[0] += l[i] * e[i].x * e[i].x, s[1] += l[i] * e[i].y * e[i].y, s[2] += l[i] * e[i].z * e[i].z;
      s[3] += l[i] * e[i].x * e[i].y, s[4] += l[i] * e[i].x * e[i].z, s[5] += l[i] * e[i].y * e[i].z;
    }
  }
  return c;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class SggxTest : public ::testing::TestWithParam<Case> {};

// Midpoint quadrature over the sphere in (θ, φ) about `axis`.
template <class F>
double Sphere(const Vec3& axis, F&& f, int nt = 4000, int nphi = 1000) {
  Frame fr = Frame::FromNormal(axis);
  double sum = 0;
  for (int i = 0; i < nt; ++i) {
    double th = (i + 0.5) * M_PI / nt;
    for (int j = 0; j < nphi; ++j) {
      double phi = (j + 0.5) * 2 * M_PI / nphi;
      Vec3 w = fr.ToWorld(Vec3(float(std::sin(th) * std::cos(phi)), float(std::sin(th) * std::sin(phi)),
                               float(std::cos(th))));
      sum += f(w) * std::sin(th);
    }
  }
  return sum * (M_PI / nt) * (2 * M_PI / nphi);
}

TEST_P(SggxTest, NormalisedReciprocalSampledExactlyAndBounded) {
  const Case& c = GetParam();
  SggxPhase p;
  const float* s = c.ctx.sggx;
  // ∫⟨ω, m⟩⁺ D(m) dm = σ(ω), and ∫ f(wo, wi) dwi = 1.
  double visible = Sphere(c.quadrature_axis, [&](const Vec3& m) {
    return std::max(0.f, Dot(kWo, m)) * SggxPhase::D(s, m);
  });
  EXPECT_NEAR(visible, SggxPhase::ProjectedArea(s, kWo), 3e-3 * SggxPhase::ProjectedArea(s, kWo));
  double total = Sphere(c.quadrature_axis, [&](const Vec3& wi) { return p.Eval(kWo, wi, c.ctx); }, 6000, 1200);
  EXPECT_NEAR(total, 1, 3e-3);
  Sampler rng(5, 5, 5, 5);
  for (int i = 0; i < 500; ++i) {
    Vec3 a = SquareToUniformSphere(rng.Next2D()), b = SquareToUniformSphere(rng.Next2D());
    double lhs = SggxPhase::ProjectedArea(s, a) * p.Eval(a, b, c.ctx);
    double rhs = SggxPhase::ProjectedArea(s, b) * p.Eval(b, a, c.ctx);
    EXPECT_NEAR(lhs, rhs, 1e-4 * std::max(lhs, rhs) + 1e-9);
  }
  int mismatches = 0;
  test::ChiSquareConfig cfg;
  cfg.axis = c.quadrature_axis;
  cfg.scale = 0.05f;
  cfg.samples = 200000;
  cfg.sub = 24;
  auto result = test::ChiSquareTest(
      cfg,
      [&](int, Vec3* w) {
        std::optional<PhaseSample> ps = p.Sample(kWo, rng.Next2D(), c.ctx);
        if (!ps) return false;
        if (std::abs(ps->pdf - p.Pdf(kWo, ps->wi, c.ctx)) > 1e-3f * ps->pdf) ++mismatches;
        *w = ps->wi;
        return true;
      },
      [&](const Vec3& wi) { return double(p.Pdf(kWo, wi, c.ctx)); });
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(result.p_value, 1e-3) << result.Describe();
  EXPECT_LT(result.failure_fraction, 1e-4) << result.Describe();
  int violations = 0;
  for (int k = 0; k < 100; ++k) {
    Vec3 axis = SquareToUniformSphere(rng.Next2D());
    float half = 0.05f + 1.5f * rng.Next1D();
    float bound = p.MaxEvalOverCone(kWo, Cone::FromAngle(axis, half), c.ctx);
    Frame fr = Frame::FromNormal(axis);
    for (int i = 0; i < 300; ++i) {
      Vec3 w = Normalize(fr.ToWorld(SquareToUniformCone(rng.Next2D(), std::cos(half))));
      if (p.Eval(kWo, w, c.ctx) > bound && ++violations < 5) ADD_FAILURE() << "above the cone bound";
    }
  }
  EXPECT_EQ(violations, 0);
}

INSTANTIATE_TEST_SUITE_P(Media, SggxTest,
                         ::testing::Values(Make("Fiber005", 0, 0.05f), Make("Fiber02", 0, 0.2f),
                                           Make("Surface02", 1, 0.2f), Make("Random", 2, 0)),
                         [](const auto& info) { return info.param.name; });

TEST(SggxPhase, IdentityIsIsotropicAndTheFiberPeaksAsMediaMdSays) {
  SggxPhase p;
  PhaseContext iso;
  Sampler rng(6, 6, 6, 6);
  for (int i = 0; i < 100; ++i) {
    Vec3 a = SquareToUniformSphere(rng.Next2D()), b = SquareToUniformSphere(rng.Next2D());
    EXPECT_NEAR(p.Eval(a, b, iso), 1 / (4 * M_PI), 1e-6);
  }
  // Fiber of roughness r: M_max = 1/(4πr) for ω ⟂ t, 1/(4πr²) for ω ∥ t.
  const float r = 0.2f;
  PhaseContext fiber;
  SggxPhase::Fiber(kAxis, r, fiber.sggx);
  EXPECT_NEAR(SggxPhase::ProjectedArea(fiber.sggx, kAxis), r, 1e-6);
  Vec3 across = Normalize(Cross(kAxis, Vec3(0, 0, 1)));
  for (const auto& [w, expect] : {std::pair{across, 1 / (4 * M_PI * r)}, {kAxis, 1 / (4 * M_PI * r * r)}}) {
    double best = 0;
    for (int i = 0; i < 200000; ++i) best = std::max(best, double(p.Eval(w, SquareToUniformSphere(rng.Next2D()), fiber)));
    EXPECT_LE(best, expect * 1.001);
    EXPECT_GE(best, expect * 0.95);
  }
}

}  // namespace
}  // namespace bdlc
