// Bsdf::BoundingLobe is conservative: for random outgoing directions, no
// incident direction — uniform over the sphere, sampled by the BSDF, or
// within a few lobe widths of the mirror direction — exceeds
//   cosine · max(0, wi.z · sign(wo.z)) + peak · LobeFalloff(shape, rate, tan²(δ/2)),
// extreme gloss included; the bound is tight at the lobe's peak; and every
// reflecting material has one (Gaussian fall-off, or rational for GGX's
// polynomial tail; transmission has none: its clusters use cube maps).
#include <gtest/gtest.h>

#include "renderer/core/frame.h"
#include "renderer/core/rng.h"
#include "renderer/materials/microfacet.h"
#include "renderer/sampling/warp.h"
#include "tests/support/bsdf_cases.h"

namespace bdlc {
namespace {

float LobeValue(const LobeBound& b, const Vec3& wo, const Vec3& wi) {
  float cos_side = std::max(0.f, wo.z >= 0 ? wi.z : -wi.z);
  float c = std::clamp(Dot(wi, b.axis), -1.f, 1.f);
  float s = Length(Cross(wi, b.axis));
  float half_tan2 = c > -1 ? std::min(Sqr(s / (1 + c)), 1e30f) : 1e30f;  // finite: no ∞/∞
  float lobe = b.peak > 0 ? b.peak * LobeFalloff(b.shape, b.rate, half_tan2) : 0.f;
  return b.cosine * cos_side + lobe;
}

bool ExpectsLobeBound(const std::string& name) { return name.find("Dielectric") == std::string::npos; }

class LobeBoundTest : public ::testing::TestWithParam<test::BsdfCase> {};

TEST_P(LobeBoundTest, NoDirectionExceedsTheBound) {
  std::shared_ptr<Bsdf> bsdf = GetParam().make();
  BsdfContext ctx{{0.5f, 0.5f}, Transport::kRadiance};
  Sampler s(91, 2, 3, 4);
  Vec3 wo0 = Normalize(Vec3(0.3f, 0.1f, 0.9f));
  std::optional<LobeBound> probe = bsdf->BoundingLobe(wo0, ctx);
  ASSERT_EQ(probe.has_value(), ExpectsLobeBound(GetParam().name));
  if (!probe) GTEST_SKIP() << GetParam().name << " has no lobe bound (by design)";
  int violations = 0;
  for (int config = 0; config < 400; ++config) {
    Vec3 wo = SquareToUniformHemisphere(s.Next2D());
    if (config % 5 == 0) wo = Normalize(Vec3(wo.x, wo.y, 1e-3f * wo.z));  // grazing
    if (config % 7 == 3) wo.z = -wo.z;  // the back side
    std::optional<LobeBound> b = bsdf->BoundingLobe(wo, ctx);
    ASSERT_TRUE(b);
    ASSERT_TRUE(std::isfinite(b->cosine) && std::isfinite(b->peak) && b->rate >= 0)
        << fmt::format("wo {}: cosine {} peak {} rate {}", wo, b->cosine, b->peak, b->rate);
    Vec3 mirror(-wo.x, -wo.y, wo.z);
    Frame around = Frame::FromNormal(mirror);
    for (int i = 0; i < 5000; ++i) {
      Vec3 wi;
      if (i < 2000) {
        wi = SquareToUniformSphere(s.Next2D());
      } else if (i < 3500) {
        // Up to a few lobe widths from the mirror direction.
        Vec2 u = s.Next2D();
        float off = GetParam().lobe_width * 4 * u.x * u.x;
        wi = around.ToWorld(Vec3(std::sin(off) * std::cos(6.2831853f * u.y),
                                 std::sin(off) * std::sin(6.2831853f * u.y), std::cos(off)));
      } else {
        std::optional<BsdfSample> smp = bsdf->Sample(wo, s.Next1D(), s.Next2D(), ctx);
        if (!smp || smp->delta) continue;
        wi = smp->wi;
      }
      wi = Normalize(wi);
      float v = bsdf->Eval(wo, wi, ctx).Max();
      float bound = LobeValue(*b, wo, wi);
      if (v > bound * 1.001f + 1e-6f && ++violations < 5)
        ADD_FAILURE() << fmt::format("wo {} wi {}: Eval {} > lobe bound {}", wo, wi, v, bound);
    }
  }
  EXPECT_EQ(violations, 0);
}

TEST_P(LobeBoundTest, TightAtThePeakAwayFromGrazing) {
  // At the mirror direction, for wo.z ≥ 0.5, the bound stays within a small
  // factor of the value (1/cos θo from cos θi ≤ 1; Fresnel ≤ 1 and the widest
  // roughness make plastic coats and anisotropic lobes looser: excluded).
  const std::string& name = GetParam().name;
  std::shared_ptr<Bsdf> bsdf = GetParam().make();
  if (!ExpectsLobeBound(name) || name.find("Anisotropic") != std::string::npos ||
      name.find("Plastic") != std::string::npos)
    GTEST_SKIP() << name << ": no tightness claim";
  BsdfContext ctx{{0.5f, 0.5f}, Transport::kRadiance};
  Sampler s(5, 4, 3, 2);
  for (int k = 0; k < 200; ++k) {
    Vec3 wo = SquareToUniformHemisphere(s.Next2D());
    if (wo.z < 0.5f) continue;
    Vec3 mirror(-wo.x, -wo.y, wo.z);
    float v = bsdf->Eval(wo, mirror, ctx).Max();
    float bound = LobeValue(*bsdf->BoundingLobe(wo, ctx), wo, mirror);
    EXPECT_LE(bound, 3 * v + 1e-4f) << fmt::format("wo {}", wo);
  }
}

TEST(LobeBound, MicrofacetDistributionsBelowTheirFalloff) {
  // D(m) ≤ scale · LobeFalloff(shape, rate, tan²θm) over random normals,
  // isotropic and anisotropic, both sides of α = 1 (GGX) and α² = 1/4 (Beckmann).
  Sampler s(3, 1, 4, 1);
  for (MicrofacetType type : {MicrofacetType::kBeckmann, MicrofacetType::kGGX}) {
    for (auto [au, av] : {std::pair{0.01f, 0.01f}, {0.3f, 0.1f}, {0.6f, 0.6f}, {0.99f, 0.5f},
                          {1.f, 1.f}, {1.5f, 0.8f}}) {
      Microfacet mf(type, au, av);
      DistributionBound b = BoundOfD(mf);
      for (int i = 0; i < 20000; ++i) {
        Vec3 m = i % 2 ? SquareToUniformHemisphere(s.Next2D()) : mf.Sample(Vec3(0, 0, 1), s.Next2D());
        if (m.z <= 0) continue;
        float t = (m.x * m.x + m.y * m.y) / (m.z * m.z);
        float bound = b.scale * LobeFalloff(b.shape, b.rate, t);
        ASSERT_LE(mf.D(m), bound * 1.0001f + 1e-6f)
            << fmt::format("type {} alpha {} {} m {}", int(type), au, av, m);
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Materials, LobeBoundTest, ::testing::ValuesIn(test::Cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace bdlc
