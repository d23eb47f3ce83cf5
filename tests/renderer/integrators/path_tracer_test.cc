// The reference path tracer against closed forms: furnaces, a point light
// over a plane, a disk light over a plane; and against itself: two seeds,
// thread counts and tile sizes.
#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "renderer/image/metrics.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

using test::LoadXml;
using test::PixelStats;
using test::RenderPt;
using test::SceneXml;

TEST(PathTracer, WhiteFurnaceSphereInUniformLightIsOne) {
  // A unit-albedo diffuse sphere lit by a uniform environment of radiance 1
  // reflects exactly what it receives: every pixel, sphere or not, is 1.
  std::string xml = SceneXml(R"(
    <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
    <shape type="sphere"><bsdf type="diffuse"><rgb name="reflectance" value="1"/></bsdf></shape>)",
                             24, 24, R"(<lookat origin="0,0,4" target="0,0,0" up="0,1,0"/>)", 35);
  auto scene = LoadXml(xml);
  Image img = RenderPt(*scene, {.spp = 64, .max_depth = -1, .rr_depth = 5, .seed = 1});
  test::Stats s = PixelStats(img);
  EXPECT_EQ(CountNonFinite(img), 0u);
  EXPECT_NEAR(s.mean, 1.0, 4 * s.stderr_mean + 1e-4) << "energy gained or lost";
  EXPECT_GT(s.min, 1 - 8 * s.stddev - 1e-3);
  EXPECT_LT(s.max, 1 + 8 * s.stddev + 1e-3);
}

// Under a uniform sky of radiance 1 anything that neither absorbs nor emits
// is invisible: every pixel is 1, whatever the paths do on the way.
void ExpectFurnace(const std::string& shapes, const char* what, int rr_depth = 5) {
  SCOPED_TRACE(what);
  auto scene = LoadXml(SceneXml(R"(<emitter type="constant"><rgb name="radiance" value="1"/></emitter>)" +
                                    shapes,
                                24, 24, R"(<lookat origin="0.3,0.4,4" target="0,0,0" up="0,1,0"/>)", 40));
  Image img = RenderPt(*scene, {.spp = 64, .max_depth = -1, .rr_depth = rr_depth, .seed = 2});
  EXPECT_EQ(CountNonFinite(img), 0u);
  for (int c = 0; c < 3; ++c) {
    test::Stats st = PixelStats(img, c);
    EXPECT_NEAR(st.mean, 1.0, 4 * st.stderr_mean + 1e-4) << "channel " << c;
  }
}

TEST(PathTracer, SpecularFurnacesAreInvisible) {
  // Glass refracts and reflects by Fresnel, with total internal reflection
  // inside; radiance scales by η² on the way in and back on the way out.
  ExpectFurnace(R"(<shape type="sphere"><bsdf type="dielectric"><float name="int_ior" value="1.5"/></bsdf></shape>)",
                "glass sphere");
  ExpectFurnace(R"(<shape type="sphere"><bsdf type="thindielectric"><float name="int_ior" value="1.5"/></bsdf></shape>)",
                "thin-glass sphere");
  // (Rough glass is no furnace: single-scattering microfacets lose what
  // masking and shadowing stop, 1.9 % here at α = 0.2; albedo_test bounds it.)
}

TEST(PathTracer, ConcaveWhiteEnclosureWithRussianRouletteIsOne) {
  // A unit-albedo open box seen from its open side: paths bounce inside
  // many times, Russian roulette (from depth 2) ends them, and must not
  // change the mean.
  ExpectFurnace(R"(<shape type="obj"><string name="filename" value=")" + std::string(BDLC_SOURCE_DIR) +
                    R"(/tests/renderer/integrators/open-box.obj"/><boolean name="face_normals" value="true"/>
                    <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="1"/></bsdf></bsdf></shape>)",
                "open box", 2);
}

TEST(PathTracer, ClosedSphereWithCentralPointLightSeesRadianceOne) {
  // Inside a closed diffuse sphere (radius 1, albedo 1/2) a point light of
  // intensity π at the centre gives direct radiance 1/2 everywhere, and the
  // interreflections L = 1/2 + L/2 sum to exactly 1.
  std::string xml = SceneXml(R"(
    <emitter type="point"><point name="position" x="0" y="0" z="0"/>
      <rgb name="intensity" value="3.14159265"/></emitter>
    <shape type="sphere"><boolean name="flip_normals" value="true"/>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>)",
                             24, 24, R"(<lookat origin="0.2,0.1,0.3" target="0,0,-1" up="0,1,0"/>)",
                             90, R"(<float name="near_clip" value="0.001"/>)");
  auto scene = LoadXml(xml);
  Image img = RenderPt(*scene, {.spp = 128, .max_depth = -1, .rr_depth = 3, .seed = 7});
  for (int c = 0; c < 3; ++c) {
    test::Stats s = PixelStats(img, c);
    EXPECT_NEAR(s.mean, 1.0, 4 * s.stderr_mean + 1e-4) << "channel " << c;
  }
  // Direct light only: exactly 1/2 (no noise: the point light is sampled
  // deterministically and every pixel sees the same geometry).
  Image direct = RenderPt(*scene, {.spp = 4, .max_depth = 2, .rr_depth = 5, .seed = 7});
  test::Stats d = PixelStats(direct);
  EXPECT_NEAR(d.min, 0.5, 2e-4);
  EXPECT_NEAR(d.max, 0.5, 2e-4);
}

TEST(PathTracer, ShippedOracleScenesRenderTheirKnownValue) {
  // scenes/furnace.xml and scenes/closed-sphere.xml: the value is 1 in both.
  for (const char* name : {"furnace.xml", "closed-sphere.xml"}) {
    SCOPED_TRACE(name);
    auto scene = LoadScene(std::string(BDLC_SOURCE_DIR) + "/scenes/" + name, {{{"spp", "32"}}});
    CameraParams cp = scene->camera().params();
    cp.width = cp.height = 16;
    scene->SetCamera(cp);
    scene->Finalize();
    Image img = RenderPt(*scene, {.spp = scene->hints().spp, .max_depth = -1, .rr_depth = 5,
                                  .seed = 4});
    test::Stats s = PixelStats(img);
    EXPECT_NEAR(s.mean, 1.0, 4 * s.stderr_mean + 1e-4);
  }
}

// Point on the plane z = 0 seen through the centre of pixel (x, y).
Vec3 PlanePoint(const Scene& scene, int x, int y) {
  Ray r = scene.camera().GenerateRay(Vec2(x + 0.5f, y + 0.5f), Vec2(0.5f, 0.5f));
  float t = -r.o.z / r.d.z;
  return r.o + r.d * t;
}

TEST(PathTracer, PointLightOverDiffusePlaneMatchesInverseSquareLaw) {
  // L = ρ/π · I cosθ / d² for direct light on a Lambertian plane.
  constexpr float kRho = 0.6f, kI = 5, kH = 1;
  std::string xml = SceneXml(fmt::format(R"(
    <emitter type="point"><point name="position" x="0.3" y="-0.2" z="{}"/>
      <rgb name="intensity" value="{}"/></emitter>
    <shape type="rectangle"><transform name="to_world"><scale value="10"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="{}"/></bsdf></shape>)",
                                         kH, kI, kRho),
                             32, 32, R"(<lookat origin="0,0,2" target="0,0,0" up="0,1,0"/>)", 50);
  auto scene = LoadXml(xml);
  Image img = RenderPt(*scene, {.spp = 1024, .max_depth = 2, .rr_depth = 5, .seed = 3});
  double worst = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      Vec3 p = PlanePoint(*scene, x, y);
      Vec3 d = Vec3(0.3f, -0.2f, kH) - p;
      float dist2 = LengthSquared(d);
      float expected = kRho / kPi * kI * (kH / std::sqrt(dist2)) / dist2;
      worst = std::max(worst, std::abs(img.at(x, y).g / expected - 1.0));
    }
  // The only noise is the jitter of sample positions within a pixel (about
  // 0.15 % at 1024 spp); the pixel mean differs from its centre value by less.
  EXPECT_LT(worst, 6e-3);
}

TEST(PathTracer, DiskLightOverDiffusePlaneMatchesViewFactor) {
  // Irradiance at distance r from the axis of a parallel disk of radius R at
  // height h with radiance Le (Howell's configuration factor):
  //   E = π Le / 2 · (1 - (h² + r² - R²) / sqrt((h² + r² + R²)² - 4 r² R²)).
  constexpr float kRho = 0.5f, kLe = 2, kR = 0.5f, kH = 1;
  std::string xml = SceneXml(fmt::format(R"(
    <shape type="disk">
      <transform name="to_world"><scale value="{}"/><rotate x="1" angle="180"/>
        <translate z="{}"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
      <emitter type="area"><rgb name="radiance" value="{}"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="10"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="{}"/></bsdf></shape>)",
                                         kR, kH, kLe, kRho),
                             16, 16, R"(<lookat origin="0,0,0.6" target="0,0,0" up="0,1,0"/>)", 90);
  auto scene = LoadXml(xml);
  Image img = RenderPt(*scene, {.spp = 512, .max_depth = 2, .rr_depth = 5, .seed = 5});
  double sum_rel = 0;
  int n = 0;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      Vec3 p = PlanePoint(*scene, x, y);
      double r2 = double(p.x) * p.x + double(p.y) * p.y, R2 = kR * kR, h2 = kH * kH;
      double E = M_PI * kLe / 2 *
                 (1 - (h2 + r2 - R2) / std::sqrt((h2 + r2 + R2) * (h2 + r2 + R2) - 4 * r2 * R2));
      double expected = kRho / M_PI * E;
      double rel = img.at(x, y).r / expected - 1;
      EXPECT_LT(std::abs(rel), 0.06) << "pixel " << x << "," << y;  // ~5σ of one pixel
      sum_rel += rel;
      ++n;
    }
  // The mean over 256 pixels averages the noise: within 1 % (the disk is a
  // 128-gon, 0.04 % smaller than the circle).
  EXPECT_LT(std::abs(sum_rel / n), 0.01);
}

TEST(PathTracer, TwoSeedsOfTheBuiltinSceneAgreeWithinNoise) {
  auto scene = MakeBuiltinScene();
  CameraParams cp = scene->camera().params();
  cp.width = cp.height = 48;
  scene->SetCamera(cp);
  scene->Finalize();
  Image a = RenderPt(*scene, {.spp = 256, .max_depth = -1, .rr_depth = 5, .seed = 1});
  Image b = RenderPt(*scene, {.spp = 256, .max_depth = -1, .rr_depth = 5, .seed = 2});
  ASSERT_EQ(CountNonFinite(a) + CountNonFinite(b), 0u);
  // Pixels are independent estimates: the mean difference has a standard
  // error estimated from the per-pixel differences themselves.
  Image diff(48, 48);
  bool identical = true;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    diff.pixels[i] = a.pixels[i] - b.pixels[i];
    identical &= a.pixels[i] == b.pixels[i];
  }
  EXPECT_FALSE(identical) << "different seeds must give different noise";
  for (int c = 0; c < 3; ++c) {
    test::Stats d = PixelStats(diff, c);
    EXPECT_LT(std::abs(d.mean), 4 * d.stderr_mean) << "channel " << c;
  }
}

TEST(PathTracer, ImageIsIdenticalForAnyThreadCountAndTileSize) {
  auto scene = MakeBuiltinScene();
  CameraParams cp = scene->camera().params();
  cp.width = cp.height = 40;
  scene->SetCamera(cp);
  scene->Finalize();
  PathTracerSettings s{.spp = 8, .max_depth = -1, .rr_depth = 3, .seed = 11};
  Image one = RenderPt(*scene, s, 1, 16);
  Image two = RenderPt(*scene, s, 2, 7);
  Image many = RenderPt(*scene, s, 2, 1);
  for (size_t i = 0; i < one.pixels.size(); ++i) {
    ASSERT_EQ(one.pixels[i], two.pixels[i]) << "pixel " << i;
    ASSERT_EQ(one.pixels[i], many.pixels[i]) << "pixel " << i;
  }
}

}  // namespace
}  // namespace bdlc
