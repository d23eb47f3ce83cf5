// Bidirectional path tracing (bdpt): its strategy weights against the
// densities they are shares of, and the images against the path tracer's —
// furnaces, the closed sphere, small boxes with every kind of light, the
// numerical hard cases — plus determinism over threads.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "renderer/core/rng.h"
#include "renderer/image/metrics.h"
#include "renderer/integrators/bdpt_weights.h"
#include "renderer/integrators/bidir_path_tracer.h"
#include "renderer/render/render_image.h"
#include "tests/support/hard_cases.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

Image RenderBdpt(const Scene& scene, int spp, uint64_t seed, int threads = 0) {
  BidirPathTracer bdpt(scene, {.spp = spp, .max_depth = -1, .rr_depth = 5, .seed = seed});
  return RenderImage(bdpt, scene.camera().width(), scene.camera().height(), 8, threads, nullptr);
}

TEST(BdptWeights, EachStrategysWeightIsItsShareOfTheUsableDensities) {
  // Random paths of 1–9 vertices, densities over 12 decades, delta
  // vertices, subsurface segments and delta lights: BalanceWeight equals p_s / Σ p_s' formed
  // directly from the products, over the strategies that can sample the
  // path, and those weights sum to 1.
  Sampler rng(1, 2, 3, 4);
  int checked = 0;
  for (int n = 0; n < 100000; ++n) {
    int k = 1 + int(rng.Next1D() * 9);
    std::vector<StrategyVertex> path(static_cast<size_t>(k));
    for (StrategyVertex& v : path) {
      v.pdf_light = std::pow(10.0, 12 * rng.Next1D() - 6);
      v.pdf_eye = std::pow(10.0, 12 * rng.Next1D() - 6);
      v.connectable = rng.Next1D() < 0.8f;
      v.subsurface_before = rng.Next1D() < 0.15f;
    }
    path[0].connectable = true;
    bool hittable = rng.Next1D() < 0.7f;
    auto usable = [&](int s) {
      return s == 0 ? hittable : path[s - 1].connectable && path[s].connectable && !path[s].subsurface_before;
    };
    auto density = [&](int s) {
      double p = 1;
      for (int i = 0; i < k; ++i) p *= i < s ? path[i].pdf_light : path[i].pdf_eye;
      return p;
    };
    double total = 0;
    for (int s = 0; s < k; ++s)
      if (usable(s)) total += density(s);
    double sum = 0;
    for (int s = 0; s < k; ++s) {
      if (!usable(s)) continue;
      double w = BalanceWeight(path, s, hittable);
      ASSERT_NEAR(w, density(s) / total, 1e-9) << "path " << n << " strategy " << s;
      sum += w;
      ++checked;
    }
    if (total > 0) {
      ASSERT_NEAR(sum, 1, 1e-9) << "path " << n;
    }
  }
  EXPECT_GT(checked, 200000);
}

TEST(BdptWeights, AZeroDensityGivesItsStrategiesNothing) {
  // A vertex the light side cannot sample (a true 0, not a delta's 1):
  // every strategy that needs it from that side gets weight 0.
  std::vector<StrategyVertex> path = {{1, 2}, {0, 3}, {4, 5}};
  EXPECT_DOUBLE_EQ(BalanceWeight(path, 1, true), 1 / (1 + 2.0));  // s' = 0 has p 2·3·5 vs 1·3·5
  EXPECT_DOUBLE_EQ(BalanceWeight(path, 0, true), 2 / 3.0);
}

using test::Combine;
using test::Estimate;
using test::PtEstimate;
using test::Window;

TEST(Bdpt, FurnacesAndTheClosedSphereRenderOne) {
  // As bdlc_test's: a unit-albedo open box and a glass sphere under a sky
  // of radiance 1, and the closed diffuse sphere of albedo 1/2 around a
  // point light (radiance 1 everywhere): bdpt renders 1 within 4 standard
  // errors of its own noise.
  std::vector<std::unique_ptr<Scene>> scenes = test::FurnaceScenes();
  for (size_t k = 0; k < scenes.size(); ++k) {
    Image img = RenderBdpt(*scenes[k], 64, 5);
    ASSERT_EQ(CountNonFinite(img), 0u) << "scene " << k;
    test::Stats st = test::PixelStats(img, 1);
    EXPECT_NEAR(st.mean, 1.0, 4 * st.stderr_mean + 2e-3) << "scene " << k;
  }
}

TEST(Bdpt, EveryStrategyAgreesAboutAMask) {
  Image img = RenderBdpt(*test::MaskedSky(), 256, 5);
  ASSERT_EQ(CountNonFinite(img), 0u);
  test::Stats st = test::PixelStats(img, 1);
  EXPECT_NEAR(st.mean, test::kMaskedSkyRadiance, 4 * st.stderr_mean + 2e-3);
}

TEST(Bdpt, ABumpMappedFurnaceNeitherGainsEnergyNorGoesBlack) {
  // As Bdlc.ABumpMappedFurnaceNeitherGainsEnergyNorGoesBlack.
  Image img = RenderBdpt(*test::BumpedFurnace(), 256, 5);
  ASSERT_EQ(CountNonFinite(img), 0u);
  test::Stats st = test::PixelStats(img, 1);
  EXPECT_LE(st.max, 1.1);
  EXPECT_GT(st.min, 0.6);
  EXPECT_GT(st.mean, 0.9);
}

TEST(Bdpt, SunAndSkyLightAFloorAsTheirIrradianceSays) {
  Image img = RenderBdpt(*test::SunSkyFloor(), 256, 5);
  test::Stats st = test::PixelStats(img, 1);
  double expected = test::SunSkyFloorRadiance().g;
  EXPECT_NEAR(st.mean, expected, 4 * st.stderr_mean + 3e-3 * expected);
}

// A small room, open toward +z for lights at infinity, around a diffuse
// and a glossy sphere; the camera inside looks at the back wall.
std::unique_ptr<Scene> LitRoom(const std::string& light, int res) {
  return test::LoadXml(test::SceneXml(R"(
    <shape type="rectangle"><transform name="to_world"><rotate x="1" angle="-90"/><translate y="-1"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><translate z="-1"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.5, 0.4"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><rotate y="1" angle="90"/><translate x="-1"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.2, 0.2"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="0.4" y="-0.6" z="-0.3"/><float name="radius" value="0.4"/>
      <bsdf type="ward"><float name="alpha_u" value="0.1"/><float name="alpha_v" value="0.1"/>
        <rgb name="specular_reflectance" value="0.4"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="-0.4" y="-0.7" z="-0.5"/><float name="radius" value="0.3"/>
      <bsdf type="roughplastic"><float name="alpha" value="0.2"/></bsdf></shape>)" + light,
                                      res, res, R"(<lookat origin="0.2,0.1,1.5" target="0,-0.3,-1" up="0,1,0"/>)",
                                      60));
}

struct LightCase {
  const char* name;
  std::string xml;
};

class BdptLight : public ::testing::TestWithParam<LightCase> {};

TEST_P(BdptLight, MatchesThePathTracer) {
  // Per kind of light, bdpt at 2 × 256 spp against pt at 2 × 4096: the
  // means agree within 0.5 % plus 4 standard errors. (Measured: within
  // 0.4 % for every light.)
  auto scene = LitRoom(GetParam().xml, 12);
  Image a = RenderBdpt(*scene, 256, 4), b = RenderBdpt(*scene, 256, 5);
  ASSERT_EQ(CountNonFinite(a) + CountNonFinite(b), 0u);
  Estimate ref = PtEstimate(*scene, 4096, 1), got = Combine(a, b);
  ASSERT_GT(ref.mean, 0);
  RecordProperty("energy", std::to_string(got.mean / ref.mean));
  EXPECT_NEAR(got.mean / ref.mean, 1, Window(ref, got, 0.005));
}

INSTANTIATE_TEST_SUITE_P(
    Lights, BdptLight,
    ::testing::Values(
        LightCase{"area", R"(<shape type="rectangle"><transform name="to_world"><scale value="0.3"/>
            <rotate x="1" angle="90"/><translate y="0.9"/></transform>
            <emitter type="area"><rgb name="radiance" value="8"/></emitter></shape>)"},
        LightCase{"sphere_area", R"(<shape type="sphere"><point name="center" x="-0.5" y="0.4" z="-0.4"/>
            <float name="radius" value="0.1"/><emitter type="area"><rgb name="radiance" value="20"/></emitter></shape>)"},
        LightCase{"point", R"(<emitter type="point"><point name="position" x="0" y="0.5" z="0"/>
            <rgb name="intensity" value="2"/></emitter>)"},
        LightCase{"spot", R"(<emitter type="spot"><transform name="to_world">
            <lookat origin="-0.5,0.8,0.5" target="0.3,-1,-0.5" up="0,1,0"/></transform>
            <rgb name="intensity" value="5"/><float name="cutoff_angle" value="30"/></emitter>)"},
        LightCase{"directional", R"(<emitter type="directional"><vector name="direction" x="-0.3" y="-1" z="-0.6"/>
            <rgb name="irradiance" value="2"/></emitter>)"},
        LightCase{"constant", R"(<emitter type="constant"><rgb name="radiance" value="0.8"/></emitter>)"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Bdpt, ErrorFallsAsOneOverTheSamples) {
  // The room under its area light, 16², against pt at 2 × 4096 spp: over
  // three seeds, 16× the samples cut the relMSE by about 16 (the
  // reference's own noise, about 1/10 of the finer error, allowed for).
  auto scene = LitRoom(R"(<shape type="rectangle"><transform name="to_world"><scale value="0.3"/>
      <rotate x="1" angle="90"/><translate y="0.9"/></transform>
      <emitter type="area"><rgb name="radiance" value="8"/></emitter></shape>)", 16);
  PathTracerSettings pts{.spp = 4096, .max_depth = -1, .rr_depth = 5, .seed = 1};
  Image ref = test::RenderPt(*scene, pts);
  pts.seed = 2;
  Image ref2 = test::RenderPt(*scene, pts);
  for (size_t i = 0; i < ref.pixels.size(); ++i) ref.pixels[i] = (ref.pixels[i] + ref2.pixels[i]) * 0.5f;
  double coarse = 0, fine = 0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    coarse += CompareImages(RenderBdpt(*scene, 32, 10 + seed), ref).rel_mse / 3;
    fine += CompareImages(RenderBdpt(*scene, 512, 20 + seed), ref).rel_mse / 3;
  }
  RecordProperty("coarse_rel_mse", std::to_string(coarse));
  RecordProperty("fine_rel_mse", std::to_string(fine));
  RecordProperty("reference_noise", std::to_string(CompareImages(ref2, ref).rel_mse));
  EXPECT_GT(coarse / fine, 9.0);
  EXPECT_LT(coarse / fine, 24.0);
}

class BdptHardCase : public ::testing::TestWithParam<test::HardCase> {};

TEST_P(BdptHardCase, RendersFiniteAndNearThePathTracer) {
  // bdpt is unbiased: on every hard case its mean is the path tracer's
  // (each two seeds) within 1 % plus 4 standard errors.
  const test::HardCase& c = GetParam();
  auto scene = test::HardScene(c, 12);
  Image a = RenderBdpt(*scene, 128, 6), b = RenderBdpt(*scene, 128, 7);
  ASSERT_EQ(CountNonFinite(a) + CountNonFinite(b), 0u);
  Estimate ref = PtEstimate(*scene, 1024, 4), got = Combine(a, b);
  ASSERT_GT(ref.mean, 0) << "the reference is black";
  RecordProperty("energy", std::to_string(got.mean / ref.mean));
  EXPECT_NEAR(got.mean / ref.mean, 1, Window(ref, got, 0.01));
}

INSTANTIATE_TEST_SUITE_P(Cases, BdptHardCase, ::testing::ValuesIn(test::HardCases()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Bdpt, SameImageForOneAndTwoThreads) {
  auto scene = test::GlossyBox(16);
  Image a = RenderBdpt(*scene, 8, 3, 1), b = RenderBdpt(*scene, 8, 3, 2);
  for (size_t i = 0; i < a.pixels.size(); ++i) ASSERT_EQ(a.pixels[i], b.pixels[i]) << i;
}

}  // namespace
}  // namespace bdlc
