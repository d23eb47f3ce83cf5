// The lightcut methods in participating media (MEDIA.md §4, §5.2, §5.8):
// the weights of real eye paths through fog, each technique's own code
// agreeing on every weight and their sum at most one; the pruning radius of
// an isotropic medium vertex against its golden values; bounds of medium
// VPLs and VPSs above every sampled value; the medium furnace (bdlc-kk at
// L_e, vpl ≤ bdlc ≤ L_e); a point light in fog keeping its direct light.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "renderer/core/rng.h"
#include "renderer/frame/vpl_frame.h"
#include "renderer/image/metrics.h"
#include "renderer/integrators/camera_sample.h"
#include "renderer/lightcuts/gather_tree.h"
#include "renderer/media/fiber_phase.h"
#include "renderer/media/henyey_greenstein.h"
#include "renderer/media/homogeneous_medium.h"
#include "renderer/media/isotropic_phase.h"
#include "renderer/media/sggx_phase.h"
#include "renderer/integrators/volume_path_tracer.h"
#include "renderer/render/render_image.h"
#include "renderer/sampling/warp.h"
#include "renderer/scene/medium_transport.h"
#include "renderer/vpl/eye_path.h"
#include "tests/support/cut_methods.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

using test::CutSettings;
using test::LoadXml;
using test::RenderCuts;

constexpr const char* kIsotropicFog =
    R"(<medium type="homogeneous" id="fog"><float name="sigmaT" value="2"/><float name="albedo" value="1"/></medium>)";
constexpr const char* kForwardFog = R"(<medium type="homogeneous" id="fog"><float name="sigmaT" value="2"/>
    <float name="albedo" value="1"/><phase type="hg"><float name="g" value="0.9"/></phase></medium>)";

TEST(BdlcMedia, RealPathsThroughFogWeighAtMostOneAndEveryTechniqueAgrees) {
  // As Bdlc.RealPathsWeighAtMostOne… on surfaces: technique j is the real
  // VPS at x_j with the VPL the light pass would store at x_{j+1}, now with
  // medium vertices on both sides and T = τ_w/d². Its w_j must be what
  // technique j+1 recomputes as w_{j−1}, and the one-loop reference's.
  for (const char* medium : {kIsotropicFog, R"(<medium type="homogeneous" id="fog"><float name="sigmaT" value="1.5"/>
      <float name="albedo" value="0.9"/><phase type="hg"><float name="g" value="0.5"/></phase></medium>)"}) {
    auto scene = LoadXml(test::MediumFurnace(medium, 16));
    VplFrame f = PrepareVplFrame(*scene, {.vpls = 2000, .seed = 7, .clamp = {}, .adaptation = 0.5f});
    std::vector<const Vpl*> emitters = test::EmitterVpls(f);
    ASSERT_GT(emitters.size(), 100u);
    WeightSettings ws{.c_clamp = 0.05, .c_d = 1};
    EyePathSettings eye{.max_depth = -1, .bidirectional = true, .weights = ws, .prune = false};
    int paths = 0, medium_vps = 0, later_weight = 0, below_one = 0;
    double worst_sum = 0, worst_mismatch = 0;
    for (uint64_t e = 0; e < 6000; ++e) {
      std::vector<Vps> chain = test::EyeChain(*scene, e, 16, eye);
      if (chain.empty()) continue;
      const Vpl& light = *emitters[Mix64(e) % emitters.size()];
      test::ClosedPath closed = test::WeighClosedPath(*scene, chain, light, ws);
      if (!closed.valid) continue;
      ++paths;
      for (const Vps& v : chain) medium_vps += v.InMedium();
      for (const PairTerms& t : closed.terms) {
        EXPECT_LE(t.tau_w, 1.f);
        EXPECT_GT(t.tau_w, 0.f);
      }
      double sum = test::ExpectTechniquesAgree(closed, e, &later_weight, &worst_mismatch);
      below_one += chain.size() >= 2 && sum < 0.999;
      worst_sum = std::max(worst_sum, sum);
    }
    RecordProperty("worst_sum", fmt::format("{:.17g}", worst_sum));
    EXPECT_GT(paths, 2000);
    EXPECT_GT(medium_vps, 2000) << "eye paths must make VPSs in the medium";
    EXPECT_GT(later_weight, 300) << "later techniques must take weight";
    // Isotropic and HG 0.5 keep M, D ≤ Γ = C_μ: μ stays 1 and w^E passes
    // what a clamp leaves to the next technique (MEDIA.md §4), so a path
    // sums below one only where its last segment is clamped.
    RecordProperty("below_one", below_one);
  }
}

TEST(BdlcMedia, AnIsotropicVertexPrunesItsSuccessorAtTheGoldenRadius) {
  // MEDIA.md §4: after a first VPS at an isotropic medium vertex v₁, the VPS
  // at v₂ is pruned iff |v₂ − v₁| ≥ √(τ_w/C_clamp)/(4π); C_clamp = 0.01:
  // d_c = 0.5919130 where τ_w = e^{−d} (σ_t = 1), 0.7957747 where τ_w = 1.
  auto scene = LoadXml(test::Scene06(
      R"(<medium type="homogeneous" id="fog"><float name="sigmaT" value="1"/><float name="albedo" value="1"/></medium>)",
      R"(<shape type="sphere"><float name="radius" value="100"/><ref name="interior" id="fog"/></shape>
      <emitter type="point"><point name="position" x="0" y="50" z="0"/><ref id="fog"/></emitter>)",
      "0,0,5", 4, 30, R"(<ref id="fog"/>)"));
  ASSERT_EQ(scene->camera_medium(), 0);
  WeightSettings ws{.c_clamp = 0.01, .c_d = 1};
  Vps v1;
  v1.hit.p = Vec3(0.f);
  v1.wo_world = Vec3(0, 0, 1);
  v1.medium = 0;
  v1.phase_fn = &scene->medium(0)->phase();
  v1.alpha_m = 1;
  for (bool attenuated : {true, false}) {
    double d_c = attenuated ? 0.5919130 : 0.7957747;
    for (double factor : {0.999, 1.001}) {
      Vec3 v2(float(d_c * factor), 0, 0);
      float tau_w = attenuated ? WeightTransmittanceBetween(*scene, v1.hit.p, v2, 0, false) : 1.f;
      if (attenuated) {
        EXPECT_NEAR(tau_w, std::exp(-d_c * factor), 1e-6);
      }
      Vps next = v1;
      next.hit.p = v2;
      next.wo_world = Vec3(-1, 0, 0);
      next.weights = StateAfterBounce(v1.weights, *scene, v1, false, v2, tau_w, ws);
      EXPECT_EQ(next.weights.Prunable(MaxDirectionalityOverLight(next), ws), factor > 1)
          << (attenuated ? "τ_w = e^-d" : "τ_w = 1") << ", d = " << factor << " d_c";
    }
  }
}

// A scene whose medium `index` has each phase function, for the bounds.
struct PhaseCase {
  const char* name;
  std::unique_ptr<PhaseFunction> (*make)();
  bool fiber, sggx;
};

TEST(BdlcMedia, BoundsOfMediumVplsAndVpsStayAboveEverySampledValue) {
  // Over random cones, each medium VPL's min(D, C_D) bound (the light
  // tree's, VplDirectionalityBound) and each medium VPS's M bound (the
  // gather tree's, MaxMaterialOverCone) against the values at random
  // directions inside: never below. Fails on a bound taken with its two
  // directions swapped, which the fiber and SGGX would show.
  const PhaseCase cases[] = {
      {"hg 0.9", [] { return std::unique_ptr<PhaseFunction>(new HenyeyGreenstein(0.9f)); }, false, false},
      {"hg -0.5", [] { return std::unique_ptr<PhaseFunction>(new HenyeyGreenstein(-0.5f)); }, false, false},
      {"fiber 0.1", [] { return std::unique_ptr<PhaseFunction>(new FiberPhase(0.1f)); }, true, false},
      {"fiber 0.05", [] { return std::unique_ptr<PhaseFunction>(new FiberPhase(0.05f)); }, true, false},
      {"sggx 0.2", [] { return std::unique_ptr<PhaseFunction>(new SggxPhase()); }, false, true},
  };
  for (const PhaseCase& c : cases) {
    SCOPED_TRACE(c.name);
    Scene scene(CameraParams{}, PixelFilter::Box());
    scene.AddMedium(std::make_shared<HomogeneousMedium>(Color(1.f), Color(1.f), c.make()));
    const PhaseFunction& phase = scene.medium(0)->phase();
    Sampler sampler(11, 0, 0, 0);
    int checked = 0;
    for (int k = 0; k < 400; ++k) {
      PhaseContext ctx;
      Vec3 axis = SquareToUniformSphere(sampler.Next2D());
      if (c.fiber) ctx.fiber = axis;
      if (c.sggx) SggxPhase::Fiber(axis, 0.2f, ctx.sggx);
      Vec3 from = SquareToUniformSphere(sampler.Next2D());
      Vpl vpl = MediumVpl(Vec3(0.f), from, 0, ctx, Color(1.f));
      VplDirectionalityBound d_bound(scene, vpl);
      Vps vps;
      vps.wo_world = from;
      vps.medium = 0;
      vps.phase_fn = &phase;
      vps.phase = StoredPhaseContext(vpl);  // as rounded in the VPL record
      Cone cone = Cone::FromAngle(SquareToUniformSphere(sampler.Next2D()), 0.02f + 1.5f * sampler.Next1D());
      float d_hat = d_bound.MaxOverCone(cone, kInfinity);
      float m_hat = MaxMaterialOverCone(vps, cone);
      for (int i = 0; i < 64; ++i) {
        Vec3 w = Frame::FromNormal(cone.axis).ToWorld(SquareToUniformCone(sampler.Next2D(), cone.cos_half));
        ASSERT_GE(d_hat, VplDirectionality(scene, vpl, w).Max()) << "VPL, cone " << k;
        ASSERT_GE(m_hat, VpsMaterial(scene, vps, w).Max()) << "VPS, cone " << k;
        ++checked;
      }
    }
    EXPECT_EQ(checked, 400 * 64);
  }
}

TEST(BdlcMedia, APhaseContextSurvivesTheVplRecord) {
  // A medium VPL keeps its phase parameters in fields it has no other use
  // for: an SGGX matrix exactly, a fiber axis to PackedUnit's 1e-4 rad.
  Sampler sampler(5, 0, 0, 0);
  for (int k = 0; k < 1000; ++k) {
    PhaseContext ctx;
    ctx.fiber = SquareToUniformSphere(sampler.Next2D());
    for (float& s : ctx.sggx) s = 4 * sampler.Next1D() - 2;
    Vpl v = MediumVpl(Vec3(1, 2, 3), Vec3(0, 0, 1), 3, ctx, Color(1.f));
    PhaseContext back = StoredPhaseContext(v);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(back.sggx[i], ctx.sggx[i]);
    EXPECT_LT(Length(back.fiber - ctx.fiber), 2e-4f);
    EXPECT_EQ(v.index, 3u);
    EXPECT_EQ(v.kind, VplKind::kMedium);
  }
}

// Mean of an image's channel 0 over 4 × 4 blocks.
std::vector<double> BlockMeans(const Image& img) {
  std::vector<double> out;
  for (int by = 0; by < img.height / 4; ++by)
    for (int bx = 0; bx < img.width / 4; ++bx) {
      double s = 0;
      for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) s += img.at(bx * 4 + x, by * 4 + y).r;
      out.push_back(s / 16);
    }
  return out;
}

TEST(BdlcMedia, TheMediumFurnaceGivesBdlcKkTheEmittedRadianceAndVplLess) {
  // MEDIA.md §5.2 with C_clamp = 0.05 (medium pairs clamped below d_c ≈
  // 0.36): bdlc-kk renders L_e = 0.5; vpl loses the clamped near field
  // (measured: 0.355); bdlc recovers it and never exceeds L_e. Four frame
  // seeds, for the VPL set's own noise (~1 % at 20000 VPLs). With HG
  // g = 0.9, where w^D binds too (D up to 15), the same one-sided order:
  // measured vpl 0.124, bdlc 0.236, bdlc-kk 0.493.
  for (const char* medium : {kIsotropicFog, kForwardFog}) {
    SCOPED_TRACE(medium);
    auto scene = LoadXml(test::MediumFurnace(medium, 16));
    std::vector<std::vector<double>> means(3);
    constexpr int kSeeds = 4;
    for (uint64_t seed = 0; seed < kSeeds; ++seed) {
      VplFrame f = PrepareVplFrame(*scene, {.vpls = 20000, .seed = seed, .clamp = 0.05f, .adaptation = 0.5f});
      EXPECT_EQ(f.vpls.medium_inconsistencies, 0u);
      std::vector<std::vector<double>> blocks(3);
      for (int m = 0; m < 3; ++m) {
        const test::CutMethod& method = test::kCutMethods[m];
        VplRenderSettings r = CutSettings(f, 16, method.bidirectional, method.kk);
        r.seed = seed;
        ImageRenderStats stats;
        Image img = RenderCuts(*scene, f, r, 0.02f, 0, &stats);
        EXPECT_EQ(CountNonFinite(img), 0u) << method.name;
        EXPECT_EQ(stats.counters.medium_inconsistencies, 0u) << method.name;
        means[m].push_back(test::PixelStats(img, 0).mean);
        blocks[m] = BlockMeans(img);
      }
      for (size_t b = 0; b < blocks[0].size(); ++b)
        EXPECT_LE(blocks[0][b], blocks[1][b] + 0.02) << "seed " << seed << ", block " << b << ": vpl above bdlc";
    }
    double mean[3], stderr_mean[3];
    for (int m = 0; m < 3; ++m) {
      double s = 0, s2 = 0;
      for (double v : means[m]) s += v, s2 += v * v;
      mean[m] = s / kSeeds;
      stderr_mean[m] = std::sqrt(std::max(0.0, s2 / kSeeds - mean[m] * mean[m]) / (kSeeds - 1));
      RecordProperty(fmt::format("{}_mean", test::kCutMethods[m].name), fmt::format("{:.5f}", mean[m]));
    }
    double tol = 4 * stderr_mean[2] + 2e-3;
    EXPECT_NEAR(mean[2], 0.5, tol) << "bdlc-kk";
    EXPECT_LT(mean[1], 0.5 + tol) << "bdlc";
    EXPECT_LT(mean[0], mean[1] - 0.05) << "vpl must lose what bdlc recovers";
    if (medium == kIsotropicFog) {
      EXPECT_NEAR(mean[1], 0.5, tol) << "bdlc: μ stays 1 in isotropic fog, as bdlc-kk's";
    }
  }
}

TEST(BdlcMedia, APointLightInFogKeepsItsDirectLightUnderAStrictClamp) {
  // A point light in a ball of fog (σ_t 2, albedo 0.5, isotropic), off the
  // frame so that every eye ray passes it at 0.1 or more (finite variance
  // for pt's next-event estimation). C_clamp = 0.01 binds on its pairs
  // within 0.8 of it: with w^C on them, bdlc-kk lost that light for good
  // (no eye path reaches a delta light; measured 0.687 of pt). Unclamped,
  // as the delta emitter's role gives, bdlc-kk and bdlc (μ = 1 in
  // isotropic fog) render pt's energy (measured 1.012); vpl, whose medium
  // VPLs stay clamped, no more than it (0.732).
  std::string xml = test::Scene06(
      R"(<medium type="homogeneous" id="fog"><float name="sigmaT" value="2"/><float name="albedo" value="0.5"/></medium>)",
      R"(<shape type="sphere"><float name="radius" value="1"/><ref name="interior" id="fog"/></shape>
    <emitter type="point"><point name="position" x="0.42" y="0" z="0"/><rgb name="intensity" value="1"/>
      <ref id="fog"/></emitter>)",
      "0,0,1.8", 16, 20);
  auto scene = LoadXml(xml);
  constexpr int kSeeds = 6;
  double pt_sum = 0, pt_sum2 = 0;
  for (int seed = 0; seed < kSeeds; ++seed) {
    VolumePathTracer pt(*scene, {.spp = 512, .max_depth = -1, .rr_depth = 5, .seed = uint64_t(seed + 1)});
    double m = test::PixelStats(RenderImage(pt, 16, 16, 16, 0, nullptr), 0).mean;
    pt_sum += m, pt_sum2 += m * m;
  }
  double pt = pt_sum / kSeeds;
  double pt_err = std::sqrt(std::max(0.0, pt_sum2 / kSeeds - pt * pt) / (kSeeds - 1));
  double mean[3] = {};
  for (uint64_t seed = 0; seed < kSeeds; ++seed) {
    VplFrame f = PrepareVplFrame(*scene, {.vpls = 20000, .seed = seed, .clamp = 0.01f, .adaptation = 0.5f});
    for (int m = 0; m < 3; ++m) {
      const test::CutMethod& method = test::kCutMethods[m];
      VplRenderSettings r = CutSettings(f, 16, method.bidirectional, method.kk);
      r.seed = seed;
      Image img = RenderCuts(*scene, f, r, 0.02f, 0);
      EXPECT_EQ(CountNonFinite(img), 0u) << method.name;
      mean[m] += test::PixelStats(img, 0).mean / kSeeds;
    }
  }
  for (int m = 0; m < 3; ++m)
    RecordProperty(fmt::format("{}_over_pt", test::kCutMethods[m].name), fmt::format("{:.4f}", mean[m] / pt));
  RecordProperty("pt", fmt::format("{:.5f} ± {:.5f}", pt, pt_err));
  ASSERT_GT(pt, 0);
  double tol = 4 * pt_err + 0.02 * pt;
  EXPECT_NEAR(mean[2], pt, tol) << "bdlc-kk";
  EXPECT_NEAR(mean[1], pt, tol) << "bdlc";
  EXPECT_LT(mean[0], pt + tol) << "vpl";
}

TEST(BdlcMedia, EquiangularSamplingTamesTheGlowOfAPointLightInView) {
  // The camera in fog (σ_t 0.5, albedo 0.5) looking at a point light in a
  // black room: the pixels whose rays pass the light get their single
  // scattering from the first VPS, whose 1/d² has infinite variance under
  // free flight alone. With the equiangular technique beside it (balance
  // heuristic), the same mean and far less noise between two frame seeds.
  std::string xml = test::Scene06(
      R"(<medium type="homogeneous" id="fog"><float name="sigmaT" value="0.5"/><float name="albedo" value="0.5"/></medium>)",
      R"(<shape type="sphere"><float name="radius" value="4"/><bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf></shape>
    <emitter type="point"><point name="position" x="0" y="0" z="0"/><rgb name="intensity" value="1"/><ref id="fog"/></emitter>)",
      "0,0,2", 16, 30, R"(<ref id="fog"/>)");
  auto scene = LoadXml(xml);
  ASSERT_GE(scene->camera_medium(), 0);
  struct Result {
    Image a, b;  // two frame seeds
    uint64_t tagged = 0;
  };
  auto render = [&](bool equiangular) {
    Result out;
    for (uint64_t seed : {1, 2}) {
      VplFrame f = PrepareVplFrame(*scene, {.vpls = 5000, .seed = seed, .clamp = 0.05f, .adaptation = 0.5f});
      VplRenderSettings r = CutSettings(f, 16, true);
      r.seed = seed;
      r.equiangular = equiangular;
      (seed == 1 ? out.a : out.b) = RenderCuts(*scene, f, r, 0.02f, 0);
    }
    return out;
  };
  Result on = render(true), off = render(false);
  for (const Image* img : {&on.a, &on.b, &off.a, &off.b}) EXPECT_EQ(CountNonFinite(*img), 0u);
  // Away from the light (outside the central 6 × 6 pixels) both estimators
  // have finite variance: the same mean within the seeds' noise.
  auto outer_mean = [](const Image& img) {
    double s = 0;
    int n = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        if (std::abs(x - 7.5) < 3 && std::abs(y - 7.5) < 3) continue;
        s += img.at(x, y).r, ++n;
      }
    return s / n;
  };
  double m_on = 0.5 * (outer_mean(on.a) + outer_mean(on.b)), m_off = 0.5 * (outer_mean(off.a) + outer_mean(off.b));
  RecordProperty("outer_mean_on", fmt::format("{:.5f}", m_on));
  RecordProperty("outer_mean_off", fmt::format("{:.5f}", m_off));
  EXPECT_NEAR(m_on, m_off, 0.03 * m_off);
  // Noise: relMSE between the two seeds' images, over the whole image.
  double noise_on = CompareImages(on.a, on.b).rel_mse, noise_off = CompareImages(off.a, off.b).rel_mse;
  RecordProperty("seed_relmse_on", fmt::format("{:.5f}", noise_on));
  RecordProperty("seed_relmse_off", fmt::format("{:.5f}", noise_off));
  EXPECT_LT(noise_on * 3, noise_off);
}

}  // namespace
}  // namespace bdlc
