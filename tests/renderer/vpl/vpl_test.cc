// Pass 1 (light tracing to VPLs) and the exhaustive VPL sum.
#include <cstring>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "renderer/image/metrics.h"
#include "renderer/integrators/vpl_exhaustive.h"
#include "renderer/render/render_image.h"
#include "renderer/vpl/vpl_pass.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

std::unique_ptr<Scene> ClosedSphere() {
  return test::LoadXml(test::SceneXml(R"(
    <emitter type="point"><point name="position" x="0" y="0" z="0"/>
      <rgb name="intensity" value="3.14159265"/></emitter>
    <shape type="sphere"><boolean name="flip_normals" value="true"/>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>)",
                                      4, 4, R"(<lookat origin="0.2,0.1,0.3" target="0,0,-1" up="0,1,0"/>)",
                                      90, R"(<float name="near_clip" value="0.001"/>)"));
}

TEST(VplPass, SameVplsForAnyThreadCount) {
  auto scene = MakeBuiltinScene();
  scene->Finalize();
  VplPassSettings s{.target_vpls = 20000, .seed = 3};
  VplSet a, b;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    a = TraceVpls(*scene, s);
  }
  {
    tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
    b = TraceVpls(*scene, s);
  }
  ASSERT_GE(a.vpls.size(), 20000u);
  ASSERT_EQ(a.vpls.size(), b.vpls.size());
  EXPECT_EQ(a.paths, b.paths);
  EXPECT_EQ(std::memcmp(a.vpls.data(), b.vpls.data(), a.bytes()), 0);
  for (const Vpl& v : a.vpls) {
    ASSERT_TRUE(v.I.IsFinite());
    ASSERT_GT(v.I.Max(), 0);
  }
  VplSet c = TraceVpls(*scene, {.target_vpls = 20000, .seed = 4});
  EXPECT_NE(std::memcmp(a.vpls.data(), c.vpls.data(), std::min(a.bytes(), c.bytes())), 0);
}

TEST(VplPass, IntensitiesAreNearlyEqualOnDiffuseSurfaces) {
  // Russian roulette by the change of flux keeps a path's flux constant on
  // grey diffuse surfaces: all surface VPLs of the sphere share one intensity.
  auto scene = ClosedSphere();
  VplSet set = TraceVpls(*scene, {.target_vpls = 5000, .seed = 1});
  float first = -1;
  for (const Vpl& v : set.vpls) {
    if (v.kind != VplKind::kSurface) continue;
    if (first < 0) first = v.I.g;
    EXPECT_NEAR(v.I.g, first, 1e-4f * first);
  }
  EXPECT_GT(first, 0);
}

// ∫ D dω over the sphere, by the midpoint rule in (θ, φ) about +z: fine in
// θ, where a narrow beam's edge is.
double DirectionalityIntegral(const Scene& scene, const Vpl& v) {
  constexpr int kTheta = 40000, kPhi = 16;
  double sum = 0;
  for (int i = 0; i < kTheta; ++i) {
    double theta = (i + 0.5) * kPi / kTheta;
    float z = float(std::cos(theta)), r = float(std::sin(theta));
    for (int j = 0; j < kPhi; ++j) {
      float phi = (j + 0.5f) * 2 * kPi / kPhi;
      sum += VplDirectionality(scene, v, Vec3(r * std::cos(phi), r * std::sin(phi), z)).g * r;
    }
  }
  return sum * (kPi / kTheta) * (2 * kPi / kPhi);
}

// Each kind of light alone; paths of one vertex, so every VPL sits on it.
struct EmitterCase {
  const char* name;
  const char* xml;
  VplKind kind;
};

class EmitterVplTest : public ::testing::TestWithParam<EmitterCase> {};

TEST_P(EmitterVplTest, CarriesThePathsFluxWithADirectionalityOfUnitIntegral) {
  // Equal intensity (ALGORITHM.md §3): a VPL on a light holds the flux of
  // its path, whatever the light, and D integrates to 1 (for a light at
  // infinity D · I is the irradiance it delivers: D = 1 / the entry area).
  // A spot whose D were normalised by 4π instead of its beam would hold
  // 4π / ∫ falloff times the flux and make C_clamp, which divides by the
  // mean intensity, that much too strict.
  auto scene = test::LoadXml(test::SceneXml(
      std::string(GetParam().xml) + R"(<shape type="sphere"><float name="radius" value="2"/>
        <bsdf type="diffuse"/></shape>)", 4, 4, R"(<lookat origin="0,0,5" target="0,0,0" up="0,1,0"/>)", 40));
  VplSet set = TraceVpls(*scene, {.target_vpls = 2000, .seed = 2, .max_depth = 2});
  ASSERT_GT(set.vpls.size(), 0u);
  // Every path starts with a VPL but for the rare direction on a sharp
  // beam's very edge, where the falloff is 0.
  EXPECT_NEAR(double(set.vertices), double(set.paths), 1e-4 * set.paths);
  double power = scene->lights()[0]->Power().g;
  if (scene->lights()[0]->IsDelta()) {
    // The coincident VPLs of a point, spot or sun are stored as one: the
    // light's whole flux.
    ASSERT_EQ(set.vpls.size(), 1u);
    EXPECT_NEAR(set.vpls[0].I.g, power, 1e-4 * power);
  } else {
    EXPECT_EQ(set.vpls.size(), set.vertices);
  }
  for (const Vpl& v : set.vpls) {
    ASSERT_EQ(v.kind, GetParam().kind);
    if (!scene->lights()[0]->IsDelta()) {
      EXPECT_NEAR(v.I.g * double(set.paths), power, 1e-4 * power);
    }
  }
  if (GetParam().kind != VplKind::kInfinite) {
    EXPECT_NEAR(DirectionalityIntegral(*scene, set.vpls[0]), 1.0, 2e-3);
  } else {
    float r = 0.5f * Length(scene->bounds().Diagonal());
    EXPECT_NEAR(VplDirectionality(*scene, set.vpls[0], Vec3(0, 0, 1)).g * kPi * r * r, 1.0, 1e-5);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Lights, EmitterVplTest,
    ::testing::Values(
        EmitterCase{"Point", R"(<emitter type="point"><point name="position" x="0" y="0" z="3"/>
          <rgb name="intensity" value="5"/></emitter>)", VplKind::kIsotropic},
        EmitterCase{"SpotWithRamp", R"(<emitter type="spot"><float name="cutoff_angle" value="30"/>
          <float name="beam_width" value="20"/><rgb name="intensity" value="5"/>
          <transform name="to_world"><lookat origin="0,0,3" target="0,0,0" up="0,1,0"/></transform></emitter>)",
                     VplKind::kSpot},
        EmitterCase{"NarrowSpot", R"(<emitter type="spot"><float name="cutoff_angle" value="8"/>
          <float name="beam_width" value="8"/><rgb name="intensity" value="5"/>
          <transform name="to_world"><lookat origin="0,0,3" target="0,0,0" up="0,1,0"/></transform></emitter>)",
                     VplKind::kSpot},
        EmitterCase{"Area", R"(<shape type="rectangle"><transform name="to_world"><translate z="3"/></transform>
          <emitter type="area"><rgb name="radiance" value="2"/></emitter></shape>)", VplKind::kCosine},
        EmitterCase{"Directional", R"(<emitter type="directional"><vector name="direction" x="0" y="0" z="-1"/>
          <rgb name="irradiance" value="3"/></emitter>)", VplKind::kInfinite},
        EmitterCase{"Constant", R"(<emitter type="constant"><rgb name="radiance" value="0.5"/></emitter>)",
                    VplKind::kInfinite}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(VplPass, NoVplOnTheBackOfAOneSidedSurface) {
  // A point light behind a one-sided diffuse sheet (its back faces the
  // light) and in front of a second one: only the second gets VPLs.
  auto scene = test::LoadXml(test::SceneXml(R"(
    <emitter type="point"><point name="position" x="0" y="0" z="-1"/><rgb name="intensity" value="1"/></emitter>
    <shape type="rectangle"><bsdf type="diffuse"/></shape>
    <shape type="rectangle"><transform name="to_world"><translate z="-2"/></transform><bsdf type="diffuse"/></shape>)",
                                            4, 4, R"(<lookat origin="0,0,3" target="0,0,0" up="0,1,0"/>)", 30));
  VplSet set = TraceVpls(*scene, {.target_vpls = 2000, .seed = 1});
  int on_sheet = 0, on_floor = 0;
  for (const Vpl& v : set.vpls) {
    if (v.kind != VplKind::kSurface) continue;
    (v.index == 0 ? on_sheet : on_floor)++;
  }
  EXPECT_EQ(on_sheet, 0);
  EXPECT_GT(on_floor, 1000);
}

TEST(VplExhaustive, ClosedSphereOracleIsOne) {
  // Inside a diffuse sphere every pair has M T D = 1/(4π²): the estimate is
  // 1/2 (direct, exact) + 1/2 · K/2, K the mean number of surface VPLs per
  // light path (geometric with mean 2, variance 2).
  auto scene = ClosedSphere();
  VplSet set = TraceVpls(*scene, {.target_vpls = 30000, .seed = 5});
  VplExhaustive vpl(*scene, set, {.eye_paths = 1, .seed = 1, .weights = {.c_clamp = kInfinity, .c_d = kInfinity}});
  Image img = RenderImage(vpl, 4, 4, 4, 0, nullptr);
  double sigma = 0.25 * std::sqrt(2.0 / double(set.paths));
  for (const Color& c : img.pixels) {
    EXPECT_NEAR(c.r, 1.0, 4 * sigma + 1e-4);
    EXPECT_NEAR(c.g, c.r, 1e-5);
  }
  EXPECT_EQ(vpl.pairs_evaluated(), 16u * set.vpls.size());  // every pair, once
}

TEST(VplExhaustive, DirectLightFromEmitterVplsMatchesPathTracing) {
  // Direct light only (max depth 2): VPLs sit on the area light, and the
  // pairs form an unbiased estimate of direct illumination (no clamping).
  auto scene = test::DiffuseBox(32);
  VplSet set = TraceVpls(*scene, {.target_vpls = 2000, .seed = 4, .max_depth = 2});
  for (const Vpl& v : set.vpls) ASSERT_EQ(v.kind, VplKind::kCosine);
  VplExhaustive vpl(*scene, set,
                    {.eye_paths = 4, .seed = 1, .max_depth = 2, .weights = {.c_clamp = kInfinity, .c_d = kInfinity}});
  Image a = RenderImage(vpl, 32, 32, 8, 0, nullptr);
  Image b = test::RenderPt(*scene, {.spp = 512, .max_depth = 2, .rr_depth = 5, .seed = 3});
  ASSERT_EQ(CountNonFinite(a), 0u);
  ImageMetrics m = CompareImages(a, b);
  EXPECT_NEAR(m.energy_ratio, 1.0, 0.02);
  EXPECT_LT(m.rel_mse, 0.01);
}

TEST(VplExhaustive, FurnacesThroughTheVplPassAreOne) {
  // Under a uniform sky of radiance 1, a unit-albedo open box seen from its
  // open side (light bounces many times inside: VPLs at every depth, light
  // paths ended by Russian roulette) and a glass sphere (no VPL or VPS on
  // it; eye paths through it end in the sky) render 1 without clamping.
  for (const char* shape :
       {R"(<shape type="obj"><string name="filename" value=")" BDLC_SOURCE_DIR
        R"(/tests/renderer/integrators/open-box.obj"/><boolean name="face_normals" value="true"/>
          <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="1"/></bsdf></bsdf></shape>)",
        R"(<shape type="sphere"><bsdf type="dielectric"/></shape>)"}) {
    SCOPED_TRACE(shape);
    auto scene = test::LoadXml(test::SceneXml(
        std::string(R"(<emitter type="constant"><rgb name="radiance" value="1"/></emitter>)") + shape,
        8, 8, R"(<lookat origin="0.3,0.4,4" target="0,0,0" up="0,1,0"/>)", 30));
    VplSet set = TraceVpls(*scene, {.target_vpls = 20000, .seed = 6});
    VplExhaustive vpl(*scene, set, {.eye_paths = 4, .seed = 2, .weights = {.c_clamp = kInfinity, .c_d = kInfinity}});
    Image img = RenderImage(vpl, 8, 8, 8, 0, nullptr);
    ASSERT_EQ(CountNonFinite(img), 0u);
    double mean = 0;
    for (const Color& c : img.pixels) mean += c.g / img.pixels.size();
    EXPECT_NEAR(mean, 1.0, 0.02);
  }
}

TEST(VplExhaustive, NarrowSpotKeepsItsDirectLightUnderTheDiffuseVplConstraint) {
  // An 8° spot has D = 1 / ∫ falloff ≈ 16 > C_D = 1. w^D applies to
  // scattering VPLs only: on the emitter it would remove direct light that
  // no other technique takes, so C_D = 1 must give the unconstrained image.
  auto scene = test::LoadXml(test::SceneXml(R"(
    <emitter type="spot"><float name="cutoff_angle" value="8"/><float name="beam_width" value="6"/>
      <rgb name="intensity" value="50"/>
      <transform name="to_world"><lookat origin="0,0,3" target="0,0,0" up="0,1,0"/></transform></emitter>
    <shape type="rectangle"><transform name="to_world"><scale value="2"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>)",
                                            16, 16, R"(<lookat origin="0,0,4" target="0,0,0" up="0,1,0"/>)",
                                            12));
  VplSet set = TraceVpls(*scene, {.target_vpls = 500, .seed = 4, .max_depth = 2});
  VplExhaustive vpl(*scene, set,
                    {.eye_paths = 4, .seed = 1, .max_depth = 2, .weights = {.c_clamp = kInfinity, .c_d = 1}});
  Image a = RenderImage(vpl, 16, 16, 8, 0, nullptr);
  Image b = test::RenderPt(*scene, {.spp = 64, .max_depth = 2, .rr_depth = 5, .seed = 3});
  EXPECT_NEAR(CompareImages(a, b).energy_ratio, 1.0, 0.02);
}

}  // namespace
}  // namespace bdlc
