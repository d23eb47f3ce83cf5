// The subsurface material's ends (subsurface_material.h): the exit's
// scattering integrates to √A √c and with the entry's weight to A · F_t, its
// samples agree with Eval and Pdf, its bounds hold, and the boundary
// reflects F_r specularly.
#include <cmath>

#include <gtest/gtest.h>

#include "renderer/core/rng.h"
#include "renderer/materials/fresnel.h"
#include "renderer/subsurface/subsurface_material.h"

namespace bdlc {
namespace {

SubsurfaceMaterial Make(float eta, Color albedo = Color(0.64f, 0.25f, 1.f)) {
  return SubsurfaceMaterial(DiffusionProfile(ProfileShape::kBurley, Color(0.1f)), MakeConstant(albedo), eta,
                            albedo.Max());
}

// ∫ over the hemisphere of f(wi) dω by the midpoint rule in (cos θ, φ).
template <class F>
Color Hemisphere(F&& f) {
  constexpr int kN = 512;
  Color sum;
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < 8; ++j) {
      float z = (i + 0.5f) / kN, phi = 2 * kPi * (j + 0.5f) / 8, s = std::sqrt(1 - z * z);
      sum += f(Vec3(s * std::cos(phi), s * std::sin(phi), z));
    }
  return sum * (2 * kPi / (kN * 8));
}

TEST(SubsurfaceMaterial, ExitScattersRootAlbedoTimesRootMeanTransmittance) {
  BsdfContext ctx{};
  for (float eta : {1.f, 1.33f, 2.5f}) {
    SCOPED_TRACE(eta);
    SubsurfaceMaterial m = Make(eta);
    const Bsdf& exit = m.exit();
    Color integral = Hemisphere([&](const Vec3& wi) { return exit.Eval(Vec3(0, 0, 1), wi, ctx); });
    Color albedo = exit.Albedo(Vec3(0, 0, 1), ctx);
    float c = eta == 1 ? 1 : 1 - FresnelDiffuseReflectance(eta);
    EXPECT_NEAR(m.mean_transmittance(), c, 1e-6f);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(integral[k], albedo[k], 2e-3f * albedo[k]);
      EXPECT_NEAR(albedo[k], std::sqrt(Color(0.64f, 0.25f, 1.f)[k] * c), 1e-5f);
    }
    // A flat surface: entering at cos θ (chosen with F_t), leaving through
    // the exit: A · F_t(cos θ) in all — the albedo the material reports.
    for (float cos_o : {1.f, 0.5f, 0.05f}) {
      float ft = 1 - m.Reflectance(cos_o);
      Color total = m.EntryWeight(ctx) * ft * integral;
      Color want = Color(0.64f, 0.25f, 1.f) * ft;
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(total[k], want[k], 2e-3f * want[k]);
      Vec3 wo(std::sqrt(1 - cos_o * cos_o), 0, cos_o);
      Color reported = m.Albedo(wo, ctx);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(reported[k], want[k] + (1 - ft), 1e-5f);
    }
  }
}

TEST(SubsurfaceMaterial, ExitSamplesAgreeWithEvalAndPdfAndStayUnderTheBounds) {
  BsdfContext ctx{};
  SubsurfaceMaterial m = Make(1.5f);
  const Bsdf& exit = m.exit();
  std::optional<LobeBound> lobe = exit.BoundingLobe(Vec3(0, 0, 1), ctx);
  ASSERT_TRUE(lobe.has_value());
  Cone cone = Cone::FromAngle(Normalize(Vec3(1, 0, 1)), 0.3f);
  float cone_bound = exit.MaxEvalOverCone(Vec3(0, 0, 1), cone, ctx);
  Sampler sampler(1, 2, 3, 4);
  int in_cone = 0;
  for (int i = 0; i < 100000; ++i) {
    std::optional<BsdfSample> s = exit.Sample(Vec3(0, 0, 1), sampler.Next1D(), sampler.Next2D(), ctx);
    ASSERT_TRUE(s.has_value());
    Color f = exit.Eval(Vec3(0, 0, 1), s->wi, ctx);
    ASSERT_NEAR(s->pdf, exit.Pdf(Vec3(0, 0, 1), s->wi, ctx), 1e-6f);
    for (int k = 0; k < 3; ++k) ASSERT_NEAR(s->weight[k], f[k] / s->pdf, 1e-4f * s->weight[k]);
    ASSERT_LE(f.Max(), lobe->cosine * s->wi.z * (1 + 1e-5f));
    if (Dot(s->wi, cone.axis) >= cone.cos_half) {
      ++in_cone;
      ASSERT_LE(f.Max(), cone_bound * (1 + 1e-5f));
    }
  }
  EXPECT_GT(in_cone, 1000);
  // Whatever side the path arrived from, nothing leaves below the exit's horizon.
  EXPECT_TRUE(exit.Eval(Vec3(0, 0, -1), Vec3(0.6f, 0, -0.8f), ctx).IsBlack());
}

TEST(SubsurfaceMaterial, TheBoundaryReflectsFresnelSpecularly) {
  BsdfContext ctx{};
  SubsurfaceMaterial none = Make(1);
  EXPECT_FALSE(none.Sample(Vec3(0, 0, 1), 0.5f, {0.5f, 0.5f}, ctx).has_value());
  EXPECT_EQ(none.Reflectance(0.3f), 0.f);
  SubsurfaceMaterial glass = Make(1.5f);
  Vec3 wo = Normalize(Vec3(0.6f, 0.2f, 0.3f));
  std::optional<BsdfSample> s = glass.Sample(wo, 0.5f, {0.5f, 0.5f}, ctx);
  ASSERT_TRUE(s.has_value());
  EXPECT_TRUE(s->delta);
  EXPECT_NEAR(s->wi.x, -wo.x, 1e-6f);
  EXPECT_NEAR(s->wi.z, wo.z, 1e-6f);
  EXPECT_NEAR(s->weight.r, FresnelDielectric(wo.z, 1.5f), 1e-6f);
}

}  // namespace
}  // namespace bdlc
