// Bidirectional lightcuts (bdlc, bdlc-kk) end to end: the weights of real
// paths through each technique's own code, pruning, the energy vpl's clamp
// loses, Kollig–Keller's convergence to the path tracer, determinism.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include <tbb/global_control.h>

#include "renderer/core/rng.h"
#include "renderer/frame/render_settings.h"
#include "renderer/frame/vpl_frame.h"
#include "renderer/image/metrics.h"
#include "renderer/integrators/camera_sample.h"
#include "renderer/integrators/vpl_exhaustive.h"
#include "renderer/integrators/vpl_lightcuts.h"
#include "renderer/render/render_image.h"
#include "renderer/vpl/eye_path.h"
#include "tests/support/cut_methods.h"
#include "tests/support/hard_cases.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

using test::CutSettings;
using test::CutMethod;
using test::kCutMethods;
using test::RenderCuts;

TEST(Bdlc, RealPathsWeighAtMostOneAndEveryTechniqueAgreesOnEachWeight) {
  // Eye paths of the glossy box, each closed by an emitter VPL: technique j
  // is the real VPS at x_j with a VPL record at x_{j+1}. The weight w_j it
  // computes must be what technique j+1 recomputes as its w_{j−1} (§4b),
  // and what the one-loop reference gives for the whole path; Σ w ≤ 1.
  // A low C_clamp makes clamping and w^μ bind on many paths. The techniques
  // agree to rounding, not to a tolerance: both sides take ψ and ω from the
  // points and round a VPL's directions alike (EyeVertexDirectionality).
  // Measured: 16,250 paths, worst Σ w = 1, worst mismatch 0.
  auto scene = test::GlossyBox(32);
  VplFrame f = PrepareVplFrame(*scene, {.vpls = 4000, .seed = 7});
  std::vector<const Vpl*> emitters = test::EmitterVpls(f);
  ASSERT_GT(emitters.size(), 100u);
  WeightSettings ws{.c_clamp = 0.05, .c_d = 1};
  EyePathSettings eye{.max_depth = -1, .bidirectional = true, .weights = ws, .prune = false};
  int paths = 0, long_paths = 0, mu_bound = 0, later_weight = 0;
  double worst_sum = 0, worst_mismatch = 0;
  for (uint64_t e = 0; e < 20000; ++e) {
    std::vector<Vps> chain = test::EyeChain(*scene, e, 32, eye);
    if (chain.empty()) continue;
    const Vpl& light = *emitters[Mix64(e) % emitters.size()];
    test::ClosedPath closed = test::WeighClosedPath(*scene, chain, light, ws);
    if (!closed.valid) continue;
    ++paths;
    size_t n = chain.size();
    long_paths += n >= 2;
    double sum = test::ExpectTechniquesAgree(closed, e, &later_weight, &worst_mismatch);
    if (n >= 2 && sum < 0.999) ++mu_bound;
    worst_sum = std::max(worst_sum, sum);
  }
  RecordProperty("paths", paths);
  RecordProperty("worst_sum", fmt::format("{:.17g}", worst_sum));
  RecordProperty("worst_relative_mismatch", fmt::format("{:.3g}", worst_mismatch));
  RecordProperty("long_paths", long_paths);
  RecordProperty("below_one", mu_bound);
  EXPECT_GT(paths, 5000);
  EXPECT_GT(long_paths, 1000) << "eye paths must go on past their first VPS";
  EXPECT_GT(later_weight, 500) << "later techniques must take weight";
  EXPECT_GT(mu_bound, 50) << "w^μ or the clamp must leave paths below one";
}

TEST(Bdlc, PruningRemovesOnlyPairsOfWeightZero) {
  // Summed over every pair, the image without pruning is the same to the
  // bit: every pair pruning dropped has weight exactly 0.
  auto scene = test::GlossyBox(10);
  VplFrame f = PrepareVplFrame(*scene, {.vpls = 1000, .seed = 4});
  for (bool kk : {false, true}) {
    VplRenderSettings r = CutSettings(f, 4, true, kk);
    r.weights.c_clamp = 0.05;
    ImageRenderStats on_stats, off_stats;
    Image on = RenderImage(VplExhaustive(*scene, f.vpls, r), 10, 10, 4, 0, &on_stats);
    r.prune = false;
    Image off = RenderImage(VplExhaustive(*scene, f.vpls, r), 10, 10, 4, 0, &off_stats);
    for (size_t i = 0; i < on.pixels.size(); ++i) ASSERT_EQ(on.pixels[i], off.pixels[i]) << kk << " " << i;
    EXPECT_GT(on_stats.counters.pruned_subpaths, 100u) << kk;
    EXPECT_EQ(off_stats.counters.pruned_subpaths, 0u) << kk;
    EXPECT_GT(off_stats.counters.sensor_points, on_stats.counters.sensor_points * 11 / 10) << kk;
  }
}

TEST(Bdlc, RecoversMostOfTheEnergyVplClampsAwayOnGloss) {
  // The glossy box of the vpl test: vpl's clamp and C_D lose about a tenth
  // (0.89); bdlc gives the clamped remainder to longer eye paths.
  auto scene = test::GlossyBox(24);
  VplFrame f = PrepareVplFrame(*scene, {.vpls = 20000, .seed = 2});
  Image pt = test::RenderPt(*scene, {.spp = 1024, .max_depth = -1, .rr_depth = 5, .seed = 2});
  ImageMetrics vpl = CompareImages(RenderCuts(*scene, f, CutSettings(f, 4, false)), pt);
  Image bdlc_image = RenderCuts(*scene, f, CutSettings(f, 4, true));
  ASSERT_EQ(CountNonFinite(bdlc_image), 0u);
  ImageMetrics bdlc = CompareImages(bdlc_image, pt);
  RecordProperty("vpl_energy", std::to_string(vpl.energy_ratio));
  RecordProperty("bdlc_energy", std::to_string(bdlc.energy_ratio));
  RecordProperty("vpl_rel_mse", std::to_string(vpl.rel_mse));
  RecordProperty("bdlc_rel_mse", std::to_string(bdlc.rel_mse));
  EXPECT_LT(bdlc.energy_ratio, 1.02);
  EXPECT_GT(bdlc.energy_ratio, vpl.energy_ratio + 0.03);
  EXPECT_LT(bdlc.rel_mse, vpl.rel_mse);
}

TEST(BdlcKk, ConvergesToThePathTracerWithErrorFallingAsOneOverN) {
  // Lambertian walls, a Lambertian area light out of view, no delta
  // material: every path has a technique whose last segment is unclamped,
  // so Kollig–Keller weighting is unbiased in the limit (ALGORITHM.md §4),
  // with the automatic clamp on. Over three frame seeds: the mean energy is
  // within 1 %, and four times the VPLs and eye paths cut the relMSE by
  // about four (measured: energy 0.999, relMSE 4.8e-3 → 8.1e-4, ratio 6.0:
  // the coarse frames add lightcut error on top).
  auto scene = test::DiffuseBox(16);
  Image pt = test::RenderPt(*scene, {.spp = 16384, .max_depth = -1, .rr_depth = 5, .seed = 9});
  auto run = [&](uint64_t vpls, int eye_paths, uint64_t seed) {
    VplFrame f = PrepareVplFrame(*scene, {.vpls = vpls, .seed = seed});
    VplRenderSettings r = CutSettings(f, eye_paths, true, true);
    r.seed = seed;
    return CompareImages(RenderCuts(*scene, f, r, 0.005f), pt);
  };
  double energy = 0, coarse = 0, fine = 0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    ImageMetrics c = run(16000, 4, seed), f = run(64000, 16, seed);
    energy += f.energy_ratio / 3;
    coarse += c.rel_mse / 3;
    fine += f.rel_mse / 3;
  }
  RecordProperty("energy", std::to_string(energy));
  RecordProperty("coarse_rel_mse", std::to_string(coarse));
  RecordProperty("fine_rel_mse", std::to_string(fine));
  EXPECT_NEAR(energy, 1.0, 0.01);
  EXPECT_GT(coarse / fine, 2.5);
  EXPECT_LT(coarse / fine, 9.0);
}

TEST(Bdlc, SameImageForOneAndTwoThreads) {
  auto scene = test::GlossyBox(16);
  VplFrame f = PrepareVplFrame(*scene, {.vpls = 5000, .seed = 3});
  for (bool kk : {false, true}) {
    Image a = RenderCuts(*scene, f, CutSettings(f, 4, true, kk), 0.02f, 1);
    Image b = RenderCuts(*scene, f, CutSettings(f, 4, true, kk), 0.02f, 2);
    for (size_t i = 0; i < a.pixels.size(); ++i) ASSERT_EQ(a.pixels[i], b.pixels[i]) << kk;
  }
}

TEST(Bdlc, FurnacesAndTheClosedSphereRenderOne) {
  // Under a uniform sky of radiance 1: a unit-albedo open box seen from its
  // open side, and a glass sphere; inside a closed diffuse sphere of albedo
  // 1/2, a point light at the centre (radiance 1 everywhere, path_tracer_
  // test). Without clamping every method gives 1; with the automatic clamp,
  // bdlc-kk still does (what a clamp removes a longer eye path takes).
  std::vector<std::unique_ptr<Scene>> scenes = test::FurnaceScenes();
  for (size_t k = 0; k < scenes.size(); ++k) {
    const Scene& scene = *scenes[k];
    VplFrame f = PrepareVplFrame(scene, {.vpls = 20000, .seed = 6});
    for (bool kk : {false, true}) {
      for (bool clamp : {false, true}) {
        if (clamp && !kk) continue;
        VplRenderSettings r = CutSettings(f, 4, true, kk);
        if (!clamp) r.weights.c_clamp = kInfinity;
        Image img = RenderCuts(scene, f, r, 0.005f);
        ASSERT_EQ(CountNonFinite(img), 0u);
        double mean = test::PixelStats(img, 1).mean;
        EXPECT_NEAR(mean, 1.0, 0.03) << "scene " << k << (kk ? " bdlc-kk" : " bdlc")
                                     << (clamp ? " clamped" : "");
      }
    }
  }
}

TEST(Bdlc, EveryRayTypeAgreesAboutAMask) {
  // test::MaskedSky renders 0.48: sky light reaches the floor through the
  // mask by VPLs at infinity (shadow rays) and by eye paths (bounce rays).
  auto scene = test::MaskedSky();
  VplFrame f = PrepareVplFrame(*scene, {.vpls = 20000, .seed = 4});
  for (const CutMethod& m : kCutMethods) {
    VplRenderSettings r = CutSettings(f, 16, m.bidirectional, m.kk);
    r.weights.c_clamp = kInfinity;
    Image img = RenderCuts(*scene, f, r, 0.005f);
    ASSERT_EQ(CountNonFinite(img), 0u);
    EXPECT_NEAR(test::PixelStats(img, 1).mean, test::kMaskedSkyRadiance, 0.015) << m.name;
  }
  test::Stats pt = test::PixelStats(
      test::RenderPt(*scene, {.spp = 1024, .max_depth = -1, .rr_depth = 5, .seed = 2}), 1);
  EXPECT_NEAR(pt.mean, test::kMaskedSkyRadiance, 4 * pt.stderr_mean + 2e-3) << "pt";
}

TEST(Bdlc, ABumpMappedFurnaceNeitherGainsEnergyNorGoesBlack) {
  // test::BumpedFurnace: every pixel at most 1 within the methods' furnace
  // tolerance (no shading frame leaks or adds light) and none dark (the
  // frame faces grazing arrivals, SurfaceHit::FaceFrameTo). Measured: mean
  // 0.947, min 0.73 (light arriving in the wedge between the bumped and the
  // geometric horizons is not scattered), max 1.018 with 2·10⁴ VPLs and
  // 1.016 with 2·10⁵ (the adjoint shading-normal factor on light paths);
  // pt at 4096 spp: max 1.004. Without FaceFrameTo: min 0 (black).
  auto scene = test::BumpedFurnace();
  VplFrame f = PrepareVplFrame(*scene, {.vpls = 20000, .seed = 9});
  for (const CutMethod& m : kCutMethods) {
    VplRenderSettings r = CutSettings(f, 16, m.bidirectional, m.kk);
    r.weights.c_clamp = kInfinity;
    Image img = RenderCuts(*scene, f, r, 0.005f);
    ASSERT_EQ(CountNonFinite(img), 0u);
    test::Stats st = test::PixelStats(img, 1);
    EXPECT_LE(st.max, 1.03) << m.name;
    EXPECT_GT(st.min, 0.6) << m.name;
    EXPECT_GT(st.mean, 0.9) << m.name;
  }
  test::Stats pt = test::PixelStats(
      test::RenderPt(*scene, {.spp = 256, .max_depth = -1, .rr_depth = 5, .seed = 2}), 1);
  EXPECT_LE(pt.max, 1.1) << "pt";
  EXPECT_GT(pt.min, 0.6) << "pt";
  EXPECT_GT(pt.mean, 0.9) << "pt";
}

TEST(Bdlc, SunAndSkyLightAFloorAsTheirIrradianceSays) {
  // test::SunSkyFloor: the sky map and the sun disc, as VPLs at infinity
  // and as what eye paths escape to, must deliver the irradiance the sky
  // and sun models integrate to.
  auto scene = test::SunSkyFloor();
  const double expected = test::SunSkyFloorRadiance().g;
  VplFrame f = PrepareVplFrame(*scene, {.vpls = 20000, .seed = 8});
  for (const CutMethod& m : kCutMethods) {
    VplRenderSettings r = CutSettings(f, 16, m.bidirectional, m.kk);
    r.weights.c_clamp = kInfinity;
    Image img = RenderCuts(*scene, f, r, 0.005f);
    ASSERT_EQ(CountNonFinite(img), 0u);
    EXPECT_NEAR(test::PixelStats(img, 1).mean / expected, 1, 0.01) << m.name;
  }
  test::Stats pt = test::PixelStats(
      test::RenderPt(*scene, {.spp = 1024, .max_depth = -1, .rr_depth = 5, .seed = 2}), 1);
  EXPECT_NEAR(pt.mean, expected, 4 * pt.stderr_mean + 3e-3 * expected) << "pt";
}

TEST(Bdlc, NarrowSkyClustersAsLeavesKeepTheSkylightAndCutThePairs) {
  // A glossy floor under a black roof at height 1 with a slot 0.1 wide,
  // under a sky of radiance 1: the roof hides most of the sky, so the cut
  // refines the sky's clusters toward single VPLs, the gloss keeping their
  // bounds high. With infinite_leaf (30°) a VPS's pair with a cluster of
  // sky VPLs within 30° of each other is estimated by a representative of
  // its own (pixel, eye path) instead: the same light, fewer pairs.
  // Measured over VPL seeds 3, 5, 7, 11 (vpl, bdlc, bdlc-kk alike here):
  // pairs 0.54–0.57 of the full cut's, means −0.4 % to +2.4 % from it.
  auto scene = test::LoadXml(test::SceneXml(R"(
    <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
    <shape type="rectangle"><transform name="to_world"><scale value="1000"/><rotate x="1" angle="-90"/></transform>
      <bsdf type="roughplastic"><float name="alpha" value="0.1"/><rgb name="diffuse_reflectance" value="0.8"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale x="500" y="1000" z="1"/><rotate x="1" angle="90"/><translate x="-500.05" y="1"/></transform>
      <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale x="500" y="1000" z="1"/><rotate x="1" angle="90"/><translate x="500.05" y="1"/></transform>
      <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf></bsdf></shape>)",
      16, 16, R"(<lookat origin="0,0.5,0" target="0,0,0" up="0,0,1"/>)", 10));
  VplFrame f = PrepareVplFrame(*scene, {.vpls = 20000, .seed = 3});
  const float chord2 = InfiniteLeafChord2(30);
  for (const CutMethod& m : kCutMethods) {
    VplRenderSettings r = CutSettings(f, 16, m.bidirectional, m.kk);
    r.weights.c_clamp = kInfinity;
    ImageRenderStats full, narrow;
    double a = test::PixelStats(RenderCuts(*scene, f, r, 0.02f, 0, &full), 1).mean;
    Image b = RenderCuts(*scene, f, r, 0.02f, 0, &narrow, chord2);
    ASSERT_EQ(CountNonFinite(b), 0u) << m.name;
    EXPECT_NEAR(test::PixelStats(b, 1).mean / a, 1, 0.03) << m.name;
    EXPECT_LT(narrow.counters.pairs * 4, full.counters.pairs * 3) << m.name;
  }
}

// A floor and a back wall under a light, and far off a closed box with a
// light four times stronger inside: most light paths, and so most VPLs,
// end in the box, where no camera ray goes.
std::unique_ptr<Scene> FloorAndHiddenRoom() {
  return test::LoadXml(test::SceneXml(R"(
    <shape type="rectangle"><transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="2"/><translate y="2" z="-2"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><rotate x="1" angle="90"/><translate y="1.5"/></transform>
      <emitter type="area"><rgb name="radiance" value="4"/></emitter></shape>
    <shape type="cube"><transform name="to_world"><translate x="50"/></transform>
      <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf></bsdf></shape>
    <shape type="sphere"><point name="center" x="50" y="0" z="0"/><float name="radius" value="0.2"/>
      <emitter type="area"><rgb name="radiance" value="20"/></emitter></shape>)",
                                      16, 16, R"(<lookat origin="0,1.2,3" target="0,0.6,-1" up="0,1,0"/>)", 60));
}

TEST(VplImportance, KeepsTheVplsTheCameraSeesWithoutChangingTheImage) {
  auto scene = FloorAndHiddenRoom();
  auto in_view = [](const VplSet& set) {
    double n = 0;
    for (const Vpl& v : set.vpls) n += v.kind == VplKind::kSurface && v.p.x < 25;
    return n / double(set.vpls.size());
  };
  // The reference without acceptance has 4× the VPLs: its few in view
  // make the image, and their noise is shared by every pixel.
  VplFrame off = PrepareVplFrame(*scene, {.vpls = 200000, .seed = 3, .importance = VplImportance::kOff});
  VplFrame automatic =
      PrepareVplFrame(*scene, {.vpls = 50000, .seed = 3, .clamp = kInfinity, .importance = VplImportance::kAuto});
  EXPECT_FALSE(off.vpls.importance);
  ASSERT_TRUE(automatic.vpls.importance) << "most candidates light nothing in view: auto turns it on";
  VplFrame clamped = PrepareVplFrame(*scene, {.vpls = 1000, .seed = 3, .importance = VplImportance::kAuto});
  EXPECT_FALSE(clamped.vpls.importance) << "under a clamp auto leaves it off";
  // Hidden candidates are still kept with p_min = 0.01 (unbiased), so the
  // share in view grows severalfold here, not to one.
  EXPECT_GT(in_view(automatic.vpls), 4 * in_view(off.vpls)) << in_view(off.vpls);
  EXPECT_GT(double(automatic.vpls.paths) / 50000, 2 * double(off.vpls.paths) / 200000)
      << "more paths per VPL";
  // Unbiased: the same image in the mean (the hidden VPLs light nothing
  // seen, the kept ones carry 1/p).
  VplRenderSettings r = CutSettings(off, 4, false);
  r.weights.c_clamp = kInfinity;
  test::Stats a = test::PixelStats(RenderCuts(*scene, off, r, 0.005f), 1);
  test::Stats b = test::PixelStats(RenderCuts(*scene, automatic, r, 0.005f), 1);
  EXPECT_NEAR(b.mean / a.mean, 1, 0.03) << a.mean << " " << b.mean;
  // A Cornell box's VPLs are all in view: auto leaves it off.
  VplFrame box = PrepareVplFrame(test::BuiltinScene(16),
                                 {.vpls = 20000, .seed = 3, .clamp = kInfinity, .importance = VplImportance::kAuto});
  EXPECT_FALSE(box.vpls.importance);
}

TEST(VplImportance, TheKeptSetIsTheSameOnAnyNumberOfThreads) {
  auto scene = FloorAndHiddenRoom();
  VplSet many = TraceVpls(*scene, {.target_vpls = 20000, .seed = 5, .importance = VplImportance::kOn});
  VplSet one;
  {
    tbb::global_control single(tbb::global_control::max_allowed_parallelism, 1);
    one = TraceVpls(*scene, {.target_vpls = 20000, .seed = 5, .importance = VplImportance::kOn});
  }
  ASSERT_TRUE(many.importance);
  ASSERT_EQ(many.vpls.size(), one.vpls.size());
  EXPECT_EQ(std::memcmp(many.vpls.data(), one.vpls.data(), many.bytes()), 0);
  EXPECT_GT(many.acceptance, 0.01);
  EXPECT_LT(many.acceptance, 0.6);
}

// Numerical hard cases (test::HardCases): bdlc and bdlc-kk render them
// finite and, in energy, near the path tracer — never above it beyond
// the noise (the weights only remove), and below it by what the method
// leaves out by design: for bdlc the D S D and D S L paths through a
// mirror or glass (ALGORITHM.md §4, golden H; bdlc-kk keeps them, the
// caustics by BSDF sampling alone, hence 128 eye paths there), and what
// clamping takes where no later technique exists. The floors sit about
// 0.05 below the energies measured (bdlc, bdlc-kk): Phong 10^4 0.99, 1.01;
// Ward α 0.005 0.96, 1.04; GGX α 0.001 0.91, 1.00; mirrors 0.71, 1.02;
// grazing 1.005 both; light through glass 0.83, 1.02; scale 10^-3 0.98,
// 0.99; 10^5 0.98, 0.99 (the same: nothing depends on the scale).
class BdlcHardCase : public ::testing::TestWithParam<test::HardCase> {};

TEST_P(BdlcHardCase, RendersFiniteAndNearThePathTracer) {
  const test::HardCase& c = GetParam();
  auto scene = test::HardScene(c, 12);
  Image pt = test::RenderPt(*scene, {.spp = 2048, .max_depth = -1, .rr_depth = 5, .seed = 4});
  ASSERT_GT(test::PixelStats(pt).mean, 0) << "the reference is black";
  VplFrame f = PrepareVplFrame(*scene, {.vpls = 20000, .seed = 6});
  for (bool kk : {false, true}) {
    Image img = RenderCuts(*scene, f, CutSettings(f, c.eye_paths, true, kk));
    ASSERT_EQ(CountNonFinite(img), 0u) << kk;
    ImageMetrics m = CompareImages(img, pt);
    RecordProperty(kk ? "kk_energy" : "bdlc_energy", std::to_string(m.energy_ratio));
    EXPECT_LT(m.energy_ratio, kk ? c.ceiling_kk : 1.06) << (kk ? "bdlc-kk" : "bdlc");
    EXPECT_GT(m.energy_ratio, kk ? c.floor_kk : c.floor_bdlc) << (kk ? "bdlc-kk" : "bdlc");
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, BdlcHardCase, ::testing::ValuesIn(test::HardCases()),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace bdlc
