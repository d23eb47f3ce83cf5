// Volumetric path tracing against closed forms (MEDIA.md §5): slab
// transmittance, furnaces that every medium must leave at L_e, the golden
// single-scattering integrals from a point light, hard cases.
#include <cmath>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/frame/render_frame.h"
#include "renderer/image/metrics.h"
#include "renderer/integrators/bidir_path_tracer.h"
#include "renderer/integrators/volume_path_tracer.h"
#include "renderer/media/sggx_phase.h"
#include "renderer/media/voxel_grid.h"
#include "renderer/render/render_image.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

using test::LoadXml;
using test::PixelStats;
using test::RenderPt;
using test::Scene06;

TEST(VolumePathTracer, ASlabTransmitsExpPerChannelAtEveryAngle) {
  // A slab 1 thick (null boundaries, no scattering) between the camera and
  // an emitter of radiance 1: a pixel is e^{−σ_c/|cos θ|}.
  const std::string media = R"(<medium type="homogeneous" id="slab">
    <rgb name="sigmaT" value="0.5, 1, 2"/><float name="albedo" value="0"/></medium>)";
  const std::string body = R"(
  <shape type="cube"><transform name="toWorld"><scale x="50" y="50" z="0.5"/></transform>
    <ref name="interior" id="slab"/></shape>
  <shape type="rectangle"><transform name="toWorld"><scale value="200"/><translate z="-3"/></transform>
    <emitter type="area"><rgb name="radiance" value="1"/></emitter></shape>)";
  for (float cos_theta : {1.f, 0.5f}) {
    float s = std::sqrt(1 - cos_theta * cos_theta);
    std::string eye = fmt::format("{},0,{}", 5 * s, 5 * cos_theta);
    auto scene = LoadXml(Scene06(media, body, eye, 4, 0.5f));
    BidirPathTracer bdpt(*scene, {.spp = 512, .max_depth = -1, .rr_depth = 5, .seed = 3});
    for (Image img : {RenderPt(*scene, {.spp = 1024, .max_depth = -1, .rr_depth = 5, .seed = 3}),
                      RenderImage(bdpt, 4, 4, 16, 0, nullptr)}) {
      EXPECT_EQ(CountNonFinite(img), 0u);
      const float sigma[3] = {0.5f, 1, 2};
      for (int c = 0; c < 3; ++c) {
        test::Stats st = PixelStats(img, c);
        double expect = std::exp(-sigma[c] / cos_theta);
        EXPECT_NEAR(st.mean, expect, 4 * st.stderr_mean + 1e-4) << "channel " << c << " cos " << cos_theta;
      }
    }
  }
}

// pt and bdpt render `scene` (test::MediumFurnace) at 0.5 everywhere.
void ExpectFurnaceImage(const Scene& scene, bool gray = true) {
  VolumePathTracer pt(scene, {.spp = 256, .max_depth = -1, .rr_depth = 8, .seed = 5});
  BidirPathTracer bdpt(scene, {.spp = 128, .max_depth = -1, .rr_depth = 8, .seed = 5});
  for (const Integrator* method : {static_cast<const Integrator*>(&pt), static_cast<const Integrator*>(&bdpt)}) {
    SCOPED_TRACE(method->name());
    Image img = RenderImage(*method, scene.camera().width(), scene.camera().height(), 16, 0, nullptr);
    EXPECT_EQ(CountNonFinite(img), 0u);
    for (int c = 0; c < 3; ++c) {
      test::Stats st = PixelStats(img, c);
      EXPECT_NEAR(st.mean, 0.5, 4 * st.stderr_mean + 1e-4) << "channel " << c;
      if (gray) EXPECT_LT(st.max, 0.5 + 10 * st.stddev + 1e-3);
    }
  }
}

// `gray`: no pixel far above the rest. With RGB extinction the balance
// strategy's per-flight weights (up to 3α per channel) compound over the
// scattering events of a path, so single pixels may lie far out; only the
// mean is checked there.
void ExpectFurnace(const std::string& medium, const char* what, bool gray = true) {
  SCOPED_TRACE(what);
  auto scene = LoadXml(test::MediumFurnace(medium));
  ExpectFurnaceImage(*scene, gray);
}

TEST(VolumePathTracer, FurnacesOfEveryPhaseAndAGridStayAtTheEmittedRadiance) {
  ExpectFurnace(R"(<medium type="homogeneous" id="fog"><float name="sigmaT" value="2"/>
    <float name="albedo" value="1"/></medium>)", "isotropic");
  ExpectFurnace(R"(<medium type="homogeneous" id="fog"><float name="sigmaT" value="2"/>
    <float name="albedo" value="1"/><phase type="hg"><float name="g" value="0.7"/></phase></medium>)",
                "hg 0.7");
  ExpectFurnace(R"(<medium type="homogeneous" id="fog"><rgb name="sigmaT" value="0.6, 2, 4"/>
    <float name="albedo" value="1"/><phase type="hg"><float name="g" value="-0.7"/></phase></medium>)",
                "hg -0.7, RGB extinction", false);
  // A grid of hashed densities 0..3 over the sphere's box.
  VoxelGrid g;
  g.res[0] = g.res[1] = g.res[2] = 12;
  g.bounds.lo = Vec3(-1, -1, -1);
  g.bounds.hi = Vec3(1, 1, 1);
  g.data.resize(12 * 12 * 12);
  for (size_t i = 0; i < g.data.size(); ++i) g.data[i] = float(Mix64(i) % 1000) * 0.003f;
  std::string path = (test::TempDir("media_furnace") / "density.vol").string();
  std::ofstream(path, std::ios::binary) << EncodeVolFile(g);
  ExpectFurnace(fmt::format(R"(<medium type="heterogeneous" id="fog">
    <volume name="density" type="gridvolume"><string name="filename" value="{}"/></volume>
    <volume name="albedo" type="constvolume"><float name="value" value="1"/></volume>
    <float name="scale" value="1.5"/></medium>)", path), "grid");
  // Gaussian fibers (γ = 0.1) along a constant axis, and swirling about z.
  ExpectFurnace(fmt::format(R"(<medium type="heterogeneous" id="fog">
    <volume name="density" type="gridvolume"><string name="filename" value="{}"/></volume>
    <volume name="albedo" type="constvolume"><float name="value" value="1"/></volume>
    <volume name="orientation" type="constvolume"><vector name="value" x="0.3" y="1" z="0.2"/></volume>
    <phase type="microflake"><float name="stddev" value="0.1"/></phase></medium>)", path), "fiber");
  VoxelGrid swirl = g;
  swirl.channels = 3;
  swirl.data.resize(3 * g.data.size());
  for (int z = 0; z < 12; ++z)
    for (int y = 0; y < 12; ++y)
      for (int x = 0; x < 12; ++x) {
        Vec3 p(-1 + (x + 0.5f) / 6, -1 + (y + 0.5f) / 6, 0);
        Vec3 t = Normalize(Vec3(-p.y, p.x, 0.3f));
        for (int c = 0; c < 3; ++c) swirl.At(x, y, z, c) = t[c];
      }
  std::string swirl_path = (test::TempDir("media_furnace") / "swirl.vol").string();
  std::ofstream(swirl_path, std::ios::binary) << EncodeVolFile(swirl);
  ExpectFurnace(fmt::format(R"(<medium type="heterogeneous" id="fog">
    <volume name="density" type="gridvolume"><string name="filename" value="{}"/></volume>
    <volume name="albedo" type="constvolume"><float name="value" value="1"/></volume>
    <volume name="orientation" type="gridvolume"><string name="filename" value="{}"/></volume>
    <phase type="microflake"><float name="stddev" value="0.1"/></phase></medium>)", path, swirl_path),
                "swirling fibers");
  // Mitsuba 3: an SGGX fiber medium (r = 0.2 about the swirl) on the grid.
  VoxelGrid S = g;
  S.channels = 6;
  S.data.resize(6 * g.data.size());
  for (size_t v = 0; v < g.voxels(); ++v)
    SggxPhase::Fiber(Vec3(swirl.data[3 * v], swirl.data[3 * v + 1], swirl.data[3 * v + 2]), 0.2f, &S.data[6 * v]);
  std::string s_path = (test::TempDir("media_furnace") / "S.vol").string();
  std::ofstream(s_path, std::ios::binary) << EncodeVolFile(S);
  SCOPED_TRACE("sggx");
  auto scene = LoadXml(fmt::format(R"(<scene version="3.0.0">
  <medium type="heterogeneous" id="fog">
    <volume name="sigma_t" type="gridvolume"><string name="filename" value="{}"/><boolean name="use_grid_bbox" value="true"/></volume>
    <float name="albedo" value="1"/>
    <phase type="sggx"><volume name="S" type="gridvolume"><string name="filename" value="{}"/>
      <boolean name="use_grid_bbox" value="true"/></volume></phase></medium>
  <sensor type="perspective"><float name="fov" value="45"/>
    <transform name="to_world"><lookat origin="0,0.3,1.8" target="0,0,0" up="0,1,0"/></transform>
    <film type="hdrfilm"><integer name="width" value="12"/><integer name="height" value="12"/></film></sensor>
  <shape type="sphere"><bsdf type="null"/><ref name="interior" id="fog"/></shape>
  <shape type="sphere"><float name="radius" value="2"/><boolean name="flip_normals" value="true"/>
    <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
    <emitter type="area"><rgb name="radiance" value="0.5"/></emitter></shape>
</scene>)", path, s_path));
  ExpectFurnaceImage(*scene);
}

// MEDIA.md §5.3: camera at 0 looking along +x inside a null-bounded sphere
// of radius t_max of HG medium, a point light of intensity 1 at p, single
// scattering only: L = ∫₀^{t_max} σ_s f_HG(ψ(t), −x̂) e^{−σ_t (t + |p − t x̂|)} / |p − t x̂|² dt.
struct SingleScatter {
  float sigma_t, sigma_s, g;
  Vec3 p;
  float t_max;
  double golden;
};

TEST(VolumePathTracer, SingleScatteringFromAPointLightMatchesTheGoldenIntegrals) {
  const SingleScatter cases[] = {
      {1, 0.5f, 0, {2, 1, 0}, 5, 4.466127577e-3},   {1, 0.5f, 0.5f, {2, 1, 0}, 5, 6.068981206e-3},
      {1, 0.5f, -0.3f, {2, 1, 0}, 5, 3.078315273e-3}, {0.1f, 0.1f, 0, {2, 0.5f, 0}, 1000, 3.325077030e-2},
      {2, 1, 0.8f, {1, 0.2f, 0.1f}, 3, 1.323643369e-1},
  };
  for (const SingleScatter& c : cases) {
    std::string media = fmt::format(R"(<medium type="homogeneous" id="fog">
      <float name="sigmaT" value="{}"/><float name="albedo" value="{}"/>
      <phase type="hg"><float name="g" value="{}"/></phase></medium>)",
                                    c.sigma_t, c.sigma_s / c.sigma_t, c.g);
    std::string body = fmt::format(R"(
    <shape type="sphere"><float name="radius" value="{}"/><ref name="interior" id="fog"/></shape>
    <emitter type="point"><point name="position" x="{}" y="{}" z="{}"/>
      <rgb name="intensity" value="1"/><ref id="fog"/></emitter>)",
                                   c.t_max, c.p.x, c.p.y, c.p.z);
    auto scene = LoadXml(Scene06(media, body, "-1,0,0", 1, 10, R"(<ref id="fog"/>)"));
    VolumePathTracer pt(*scene, {.spp = 1, .max_depth = 2, .rr_depth = 100, .seed = 9});
    RenderCounters counters;
    const int n = 1000000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
      Sampler s(9, kCameraDomain, 0, uint64_t(i));
      float L = pt.Li(Ray{Vec3(0, 0, 0), Vec3(1, 0, 0)}, scene->camera_medium(), s, &counters).r;
      sum += L;
      sum2 += double(L) * L;
    }
    double mean = sum / n, err = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
    EXPECT_NEAR(mean, c.golden, 4 * err + 1e-4 * c.golden)
        << fmt::format("σ_t {} σ_s {} g {} p {} t_max {}", c.sigma_t, c.sigma_s, c.g, c.p, c.t_max);
  }
}

TEST(VolumePathTracer, SingleScatteringThroughASlabUnderTheSunMatchesTheClosedForms) {
  // MEDIA.md §5.3: a slab of optical depth τ = 1 (albedo 0.8, HG g = 0.5)
  // under a directional light of irradiance 1 at normal incidence; seen at
  // μ = |cos| from the normal, order 1: transmitted
  // α f (e^{−τ} − e^{−τ/μ})/(1 − μ), reflected α f (1 − e^{−τ(1 + 1/μ)})/(1 + μ),
  // f the phase function at the beam–exit angle.
  const float alpha = 0.8f, g = 0.5f;
  std::string media = R"(<medium type="homogeneous" id="slab"><float name="sigmaT" value="1"/>
    <float name="albedo" value="0.8"/><phase type="hg"><float name="g" value="0.5"/></phase></medium>)";
  std::string body = R"(
  <shape type="cube"><transform name="toWorld"><scale x="1000" y="1000" z="0.5"/><translate z="0.5"/></transform>
    <ref name="interior" id="slab"/></shape>
  <emitter type="directional"><vector name="direction" x="0" y="0" z="-1"/><rgb name="irradiance" value="1"/></emitter>)";
  auto scene = LoadXml(Scene06(media, body, "0,0,5", 1, 10));
  VolumePathTracer pt(*scene, {.spp = 1, .max_depth = 2, .rr_depth = 100, .seed = 4});
  auto hg = [&](double cos_s) { return (1 - g * g) / (4 * M_PI * std::pow(1 + g * g - 2 * g * cos_s, 1.5)); };
  for (double mu : {0.5, 0.8}) {
    double sin_t = std::sqrt(1 - mu * mu);
    struct View {
      const char* name;
      Vec3 o, d;
      double expect;
    } views[] = {
        {"transmitted", Vec3(0, 0, -1), Vec3(float(sin_t), 0, float(mu)),
         alpha * hg(mu) * (std::exp(-1.0) - std::exp(-1 / mu)) / (1 - mu)},
        {"reflected", Vec3(0, 0, 2), Vec3(float(sin_t), 0, float(-mu)),
         alpha * hg(-mu) * (1 - std::exp(-(1 + 1 / mu))) / (1 + mu)},
    };
    for (const View& v : views) {
      RenderCounters counters;
      const int n = 400000;
      double sum = 0, sum2 = 0;
      for (int i = 0; i < n; ++i) {
        Sampler s(4, kCameraDomain, uint64_t(mu * 10), uint64_t(i));
        double L = pt.Li(Ray{v.o, v.d}, -1, s, &counters).g;
        sum += L;
        sum2 += L * L;
      }
      double mean = sum / n, err = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
      EXPECT_NEAR(mean, v.expect, 4 * err + 1e-5 * v.expect) << v.name << " at μ " << mu;
    }
  }
}

TEST(VolumePathTracer, BdptAgreesWithPtOnTheShippedScenes) {
  // The image's energy by pt and by bdpt, each as the mean of 6 seeds with
  // its standard error from their spread (their tails are heavy: a spot in
  // fog, dense smoke).
  for (const char* name : {"fog-box-g0", "fog-box-rgb", "smoke"}) {
    SceneLoadOptions options;
    options.defines = {{"res", "16"}};
    auto scene = LoadScene(std::string(BDLC_SOURCE_DIR) + "/scenes/media/" + name + ".xml", options);
    scene->Finalize();
    ASSERT_EQ(scene->camera().width(), 16);
    auto energy = [&](auto make) {
      const int seeds = 6;
      double sum = 0, sum2 = 0;
      for (int seed = 0; seed < seeds; ++seed) {
        auto method = make(uint64_t(seed + 1));
        double m = PixelStats(RenderImage(*method, 16, 16, 16, 0, nullptr)).mean;
        sum += m, sum2 += m * m;
      }
      double mean = sum / seeds;
      return std::pair{mean, std::sqrt(std::max(0.0, sum2 / seeds - mean * mean) / (seeds - 1))};
    };
    auto [pt, pt_err] = energy([&](uint64_t seed) {
      return std::make_unique<VolumePathTracer>(*scene, PathTracerSettings{.spp = 256, .max_depth = -1, .rr_depth = 5, .seed = seed});
    });
    auto [bd, bd_err] = energy([&](uint64_t seed) {
      return std::make_unique<BidirPathTracer>(*scene, BdptSettings{.spp = 64, .max_depth = -1, .rr_depth = 5, .seed = 100 + seed});
    });
    EXPECT_NEAR(pt, bd, 4 * std::hypot(pt_err, bd_err) + 0.003 * pt)
        << fmt::format("{}: pt {} ± {}, bdpt {} ± {}", name, pt, pt_err, bd, bd_err);
  }
}

// The hard cases of issue 21 for the unbiased methods: finite, and where a
// closed form exists, on it.
// The lightcut methods on a hard case's document: no non-finite pixel, and
// each method's mean in its window [lo, hi] (vpl, bdlc, bdlc-kk).
void ExpectLightcutsWithin(const std::string& xml, const double (&lo)[3], const double (&hi)[3],
                           const char* what) {
  const char* methods[] = {"vpl", "bdlc", "bdlc-kk"};
  for (int m = 0; m < 3; ++m) {
    RenderSettings settings;
    settings.method = methods[m];
    settings.vpls = 5000;
    settings.eye_paths = 8;
    settings.adaptation = 0.5f;  // no pre-pass: C_clamp from L_a = 0.5
    auto frame = PrepareFrame(LoadSceneFromString(xml, "test.xml", "."), settings);
    const Camera& cam = frame->scene->camera();
    ImageRenderStats st;
    Image img = RenderImage(*frame->integrator, cam.width(), cam.height(), 16, 0, &st);
    EXPECT_EQ(CountNonFinite(img), 0u) << what << " " << methods[m];
    EXPECT_EQ(st.counters.nonfinite_samples, 0u) << what << " " << methods[m];
    double mean = PixelStats(img).mean;
    EXPECT_GE(mean, lo[m]) << what << " " << methods[m];
    EXPECT_LE(mean, hi[m]) << what << " " << methods[m];
    ::testing::Test::RecordProperty(fmt::format("{}_{}", what, methods[m]), fmt::format("{:.6f}", mean));
  }
}

TEST(VolumePathTracer, HardCasesStayFiniteAndOnTheirClosedForms) {
  auto both = [](const Scene& scene, int spp) {
    VolumePathTracer pt(scene, {.spp = spp, .max_depth = -1, .rr_depth = 8, .seed = 21});
    BidirPathTracer bdpt(scene, {.spp = spp / 2, .max_depth = -1, .rr_depth = 8, .seed = 22});
    int w = scene.camera().width(), h = scene.camera().height();
    return std::pair{RenderImage(pt, w, h, 16, 0, nullptr), RenderImage(bdpt, w, h, 16, 0, nullptr)};
  };
  const std::string body = R"(
  <shape type="cube"><transform name="toWorld"><scale x="50" y="50" z="0.5"/></transform>
    <ref name="interior" id="slab"/></shape>
  <shape type="rectangle"><transform name="toWorld"><scale value="200"/><translate z="-3"/></transform>
    <emitter type="area"><rgb name="radiance" value="1"/></emitter></shape>)";
  // Optical depths 10⁴ (nothing through) and 10⁻⁶ (everything through),
  // albedo 0.9: the transmitted part is e^{−τ}, the scattered one ≤ what
  // an albedo-1 slab would add.
  for (const auto& [tau, lo, hi] : {std::tuple{1e4, 0.0, 0.05}, {1e-6, 1 - 1e-5, 1 + 1e-5}}) {
    std::string xml = Scene06(fmt::format(R"(<medium type="homogeneous" id="slab">
      <float name="sigmaT" value="{}"/><float name="albedo" value="0.9"/></medium>)", tau),
                              body, "0,0,5", 4, 0.5f);
    ExpectLightcutsWithin(xml, {lo, lo, lo}, {hi, hi, hi}, tau > 1 ? "slab_tau_1e4" : "slab_tau_1e-6");
    auto scene = LoadXml(xml);
    auto [a, b] = both(*scene, 64);
    for (const Image* img : {&a, &b}) {
      EXPECT_EQ(CountNonFinite(*img), 0u) << "τ " << tau;
      test::Stats st = PixelStats(*img);
      EXPECT_GE(st.mean, lo) << "τ " << tau;
      EXPECT_LE(st.mean, hi) << "τ " << tau;
    }
  }
  // HG g = ±0.99 and fibers of γ = 0.01 in the furnace: still 0.5. The
  // lightcut methods: finite; bdlc-kk within 10 % of 0.5 (D up to 1.6·10³
  // makes its 5000 VPLs noisy: measured 0.509, 0.500, 0.498); vpl and bdlc
  // below L_e, what their clamp and w^D remove (measured vpl 0.04–0.11,
  // bdlc 0.20–0.35).
  const double kLo[3] = {0, 0, 0.45}, kHi[3] = {0.5, 0.52, 0.55};
  for (const char* g : {"0.99", "-0.99"}) {
    std::string medium = fmt::format(R"(<medium type="homogeneous" id="fog"><float name="sigmaT" value="2"/>
    <float name="albedo" value="1"/><phase type="hg"><float name="g" value="{}"/></phase></medium>)", g);
    ExpectFurnace(medium, g);
    ExpectLightcutsWithin(test::MediumFurnace(medium), kLo, kHi, g[0] == '-' ? "hg_-0.99" : "hg_0.99");
  }
  VoxelGrid g;
  g.res[0] = g.res[1] = g.res[2] = 4;
  g.bounds.lo = Vec3(-1, -1, -1);
  g.bounds.hi = Vec3(1, 1, 1);
  g.data.assign(64, 1.f);
  std::string path = (test::TempDir("media_hard") / "ones.vol").string();
  std::ofstream(path, std::ios::binary) << EncodeVolFile(g);
  std::string fiber = fmt::format(R"(<medium type="heterogeneous" id="fog">
    <volume name="density" type="gridvolume"><string name="filename" value="{}"/></volume>
    <volume name="albedo" type="constvolume"><float name="value" value="1"/></volume>
    <volume name="orientation" type="constvolume"><vector name="value" x="0" y="1" z="0"/></volume>
    <phase type="microflake"><float name="stddev" value="0.01"/></phase></medium>)", path);
  ExpectFurnace(fiber, "fiber γ 0.01");
  ExpectLightcutsWithin(test::MediumFurnace(fiber), kLo, kHi, "fiber_0.01");
  // A point light 10⁻⁴ from where the fog is densest around the camera's
  // view, and the camera itself inside a grid medium: finite.
  std::string near_xml = Scene06(fmt::format(R"(<medium type="heterogeneous" id="fog">
    <volume name="density" type="gridvolume"><string name="filename" value="{}"/></volume>
    <volume name="albedo" type="constvolume"><float name="value" value="0.9"/></volume>
    <float name="scale" value="3"/></medium>)", path),
                              R"(<shape type="cube"><ref name="interior" id="fog"/></shape>
    <emitter type="point"><point name="position" x="0" y="0" z="0.0001"/><rgb name="intensity" value="1"/>
      <ref id="fog"/></emitter>)",
                              "0,0.2,0.5", 8, 60, R"(<ref id="fog"/>)");
  auto near = LoadXml(near_xml);
  auto [a, b] = both(*near, 16);
  // pt at 16 spp is itself noisy here (bdpt at 8 reads 1.39 against its
  // 1.15): bdlc and bdlc-kk within 30 % of pt (measured 1.112), vpl below.
  double pt_mean = PixelStats(a).mean;
  const double near_lo[3] = {0, 0.7 * pt_mean, 0.7 * pt_mean}, near_hi[3] = {1.3 * pt_mean, 1.3 * pt_mean, 1.3 * pt_mean};
  ExpectLightcutsWithin(near_xml, near_lo, near_hi, "near_point_light");
  EXPECT_EQ(CountNonFinite(a), 0u);
  EXPECT_EQ(CountNonFinite(b), 0u);
  EXPECT_GT(PixelStats(a).mean, 0);
}

TEST(VolumePathTracer, TheShippedMediaScenesRenderFinite) {
  // Every method, at sizes that keep the cloth's dense pairs affordable.
  int scenes = 0;
  for (const char* name : {"fog-box-g0", "fog-box-g05", "fog-box-g09", "fog-box-rgb", "smoke", "cloth"}) {
    SceneLoadOptions options;
    options.defines = {{"res", "12"}, {"spp", "8"}};
    auto scene = LoadScene(std::string(BDLC_SOURCE_DIR) + "/scenes/media/" + name + ".xml", options);
    scene->Finalize();
    ASSERT_TRUE(scene->has_media()) << name;
    VolumePathTracer pt(*scene, {.spp = 16, .max_depth = -1, .rr_depth = 5, .seed = 1});
    ImageRenderStats stats;
    ASSERT_EQ(scene->camera().width(), 12);
    Image img = RenderImage(pt, 12, 12, 16, 0, &stats);
    EXPECT_EQ(CountNonFinite(img), 0u) << name;
    EXPECT_GT(PixelStats(img).mean, 0) << name << " is black";
    EXPECT_EQ(stats.counters.medium_inconsistencies, 0u) << name;
    for (const char* method : {"bdpt", "vpl", "bdlc", "bdlc-kk"}) {
      RenderSettings settings;
      settings.method = method;
      settings.width = settings.height = 6;  // the cloth's pairs track through dense fibers
      settings.spp = 4;
      settings.vpls = 2000;
      settings.eye_paths = 2;
      settings.adaptation = 0.1f;  // no pre-pass
      std::unique_ptr<RenderFrame> frame = PrepareFrame(LoadScene(std::string(BDLC_SOURCE_DIR) + "/scenes/media/" + name + ".xml", options), settings);
      ImageRenderStats st;
      Image im = RenderImage(*frame->integrator, 6, 6, 16, 0, &st);
      EXPECT_EQ(CountNonFinite(im), 0u) << name << " " << method;
      EXPECT_GT(PixelStats(im).mean, 0) << name << " " << method << " is black";
      EXPECT_EQ(st.counters.medium_inconsistencies, 0u) << name << " " << method;
      EXPECT_EQ(st.counters.nonfinite_samples, 0u) << name << " " << method;
    }
    ++scenes;
  }
  EXPECT_EQ(scenes, 6);
}

TEST(VolumePathTracer, RaysMeetingABoundaryFromTheWrongMediumAreCountedAndStop) {
  // The camera sits inside a sphere whose interior is fog but declares no
  // medium itself: its rays reach the sphere from inside while in vacuum.
  std::string media = R"(<medium type="homogeneous" id="fog"><float name="sigmaT" value="0.5"/></medium>)";
  std::string body = R"(
  <shape type="sphere"><float name="radius" value="3"/><ref name="interior" id="fog"/></shape>
  <emitter type="constant"><rgb name="radiance" value="1"/></emitter>)";
  auto wrong = LoadXml(Scene06(media, body, "0,0,1", 4, 30));
  VolumePathTracer pt(*wrong, {.spp = 4, .max_depth = -1, .rr_depth = 5, .seed = 1});
  ImageRenderStats stats;
  Image img = RenderImage(pt, 4, 4, 16, 1, &stats);
  EXPECT_EQ(stats.counters.medium_inconsistencies, 16u * 4) << "every camera ray";
  EXPECT_EQ(PixelStats(img).max, 0) << "an inconsistent ray carries no light";
  // Declared, it is consistent: e^{−0.5·(distance to the sphere)} of the sky.
  auto right = LoadXml(Scene06(media, body, "0,0,1", 4, 30, R"(<ref id="fog"/>)"));
  VolumePathTracer pt2(*right, {.spp = 4, .max_depth = -1, .rr_depth = 5, .seed = 1});
  ImageRenderStats ok;
  RenderImage(pt2, 4, 4, 16, 1, &ok);
  EXPECT_EQ(ok.counters.medium_inconsistencies, 0u);
}

}  // namespace
}  // namespace bdlc
