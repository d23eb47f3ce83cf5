// Lights: sampled directions follow the densities the path tracer uses for
// MIS (chi-square), emitted radiance agrees between sampling and hitting,
// and the analytic lights have their closed forms.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/core/rng.h"
#include "renderer/lights/area_light.h"
#include "renderer/lights/delta_lights.h"
#include "renderer/image/image_io.h"
#include "renderer/lights/environment_light.h"
#include "renderer/scene/loader/scene_loader.h"
#include "tests/support/chi_square.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

Image SkyImage() {
  // A smooth gradient with a small, 1000× brighter sun: the importance
  // sampler must find the sun and still cover the dim rest.
  Image img(64, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x) img.at(x, y) = Color(0.2f + x / 64.f, 0.5f, 1.f - y / 40.f);
  // (Where the chi-square's bins are coarse: its midpoint integration of
  // the pdf's sharp texel edges is then exact enough. At texels 40-41 the
  // sun lands where fine bins cut its edges and the expected counts err.)
  img.at(8, 10) = Color(800.f);
  img.at(9, 10) = Color(600.f, 500.f, 400.f);
  return img;
}

TEST(EnvironmentMap, SamplingMatchesPdfAndRadiance) {
  EnvironmentMapLight env(SkyImage(), Transform::Rotate(Vec3(1, 0, 0), 30), 2.f);
  env.Prepare(Vec3(0), 1);
  Sampler s(3, 1, 4, 1);
  int mismatches = 0;
  test::ChiSquareConfig c;
  c.scale = 3;
  c.samples = 500000;
  auto r = test::ChiSquareTest(
      c,
      [&](int, Vec3* w) {
        LightSample ls = env.SampleLi(Vec3(0), s.Next2D());
        if (!(ls.pdf > 0)) return false;
        if (std::abs(ls.pdf - env.PdfBackground(ls.wi)) > 1e-3f * ls.pdf) ++mismatches;
        Color bg = env.Background(ls.wi);
        for (int k = 0; k < 3; ++k)
          if (std::abs(bg[k] - ls.radiance[k]) > 1e-3f * bg[k] + 1e-5f) ++mismatches;
        *w = ls.wi;
        return true;
      },
      [&](const Vec3& w) { return double(env.PdfBackground(w)); });
  EXPECT_LE(mismatches, c.samples / 5000);
  EXPECT_NEAR(r.pdf_integral, 1.0, 3e-3) << r.Describe();
  EXPECT_GT(r.p_value, 1e-4) << r.Describe();
}

TEST(EnvironmentMap, OrientationIsMitsubasAndFollowsToWorld) {
  // Mitsuba (0.6 and 3) maps a lat-long image so that its left edge looks
  // along −z, its centre along +z, a quarter of the way in along +x, and
  // its top row up (+y). A red block at the centre of the horizon and a
  // green one a quarter in; loaded through the XML with and without a
  // rotation of 90° about +y, which takes +z to +x and +x to −z.
  std::string dir = test::TempDir("envmap_orientation").string();
  Image img(16, 8);
  for (int y : {3, 4})
    for (int x : {7, 8}) img.at(x, y) = Color(10, 0, 0);
  for (int y : {3, 4})
    for (int x : {3, 4}) img.at(x, y) = Color(0, 10, 0);
  WriteExr(dir + "/map.exr", img);
  auto load = [&](const std::string& transform) {
    std::ofstream(dir + "/scene.xml") << test::SceneXml(
        R"(<emitter type="envmap"><string name="filename" value="map.exr"/>)" + transform + "</emitter>",
        4, 4, R"(<lookat origin="0,0,0" target="0,0,1" up="0,1,0"/>)", 40);
    auto scene = LoadScene(dir + "/scene.xml", {});
    scene->Finalize();
    return scene;
  };
  auto plain = load("");
  const Light& a = *plain->infinite_lights()[0];
  EXPECT_NEAR(a.Background(Vec3(0, 0, 1)).r, 10, 1e-3);
  EXPECT_NEAR(a.Background(Vec3(1, 0, 0)).g, 10, 1e-3);
  EXPECT_EQ(a.Background(Vec3(0, 0, -1)).Max(), 0);
  EXPECT_EQ(a.Background(Vec3(-1, 0, 0)).Max(), 0);
  EXPECT_EQ(a.Background(Vec3(0, 1, 0)).Max(), 0);
  auto turned = load(R"(<transform name="to_world"><rotate y="1" angle="90"/></transform>)");
  const Light& b = *turned->infinite_lights()[0];
  EXPECT_NEAR(b.Background(Vec3(1, 0, 0)).r, 10, 1e-3);
  EXPECT_NEAR(b.Background(Vec3(0, 0, -1)).g, 10, 1e-3);
  EXPECT_EQ(b.Background(Vec3(0, 0, 1)).Max(), 0);
  std::filesystem::remove_all(dir);
}

TEST(EnvironmentMap, UniformMapIsAFurnace) {
  // A constant map of value 1 around a white sphere: every pixel is 1, with
  // light arriving through importance-sampled NEE and BSDF sampling alike.
  Image one(16, 8);
  for (Color& c : one.pixels) c = Color(1.f);
  std::string tmp = "/tmp/bdlc_light_test_uniform.exr";
  WriteExr(tmp, one);
  std::string xml = test::SceneXml(R"(
    <emitter type="envmap"><string name="filename" value=")" + tmp + R"("/></emitter>
    <shape type="sphere"><bsdf type="diffuse"><rgb name="reflectance" value="1"/></bsdf></shape>)",
                                   16, 16, R"(<lookat origin="0,0,4" target="0,0,0" up="0,1,0"/>)", 35);
  auto scene = test::LoadXml(xml);
  Image img = test::RenderPt(*scene, {.spp = 64, .max_depth = -1, .rr_depth = 5, .seed = 2});
  test::Stats st = test::PixelStats(img);
  EXPECT_NEAR(st.mean, 1.0, 4 * st.stderr_mean + 1e-4);
  std::remove(tmp.c_str());
}

TEST(AreaLight, SphereLightDensityIntegratesToItsSolidAngle) {
  // Uniform-area sampling of a sphere light, converted to solid angle at a
  // point outside: E[1/pdf] over the samples (failed ones count 0) is the
  // solid angle the sphere subtends, 2π(1 - sqrt(1 - (r/d)²)); and the pdf of
  // each sample equals PdfLi at the point a ray in that direction hits.
  auto scene = test::LoadXml(test::SceneXml(R"(
    <shape type="sphere"><point name="center" x="0" y="0" z="3"/><float name="radius" value="1"/>
      <emitter type="area"><rgb name="radiance" value="1"/></emitter></shape>)",
                                            4, 4, R"(<lookat origin="0,0,-1" target="0,0,0" up="0,1,0"/>)"));
  const Light& light = *scene->lights()[0];
  Vec3 ref(0.2f, -0.1f, 0);
  double d = Length(Vec3(0, 0, 3) - ref);
  double omega = 2 * M_PI * (1 - std::sqrt(1 - 1 / (d * d)));
  Sampler s(8, 8, 8, 8);
  constexpr int kN = 400000;
  double sum = 0, sum2 = 0;
  int mismatches = 0;
  for (int i = 0; i < kN; ++i) {
    LightSample ls = light.SampleLi(ref, s.Next2D());
    if (!(ls.pdf > 0)) continue;
    double w = 1 / ls.pdf;
    sum += w;
    sum2 += w * w;
    if (i % 16 == 0) {
      std::optional<SurfaceHit> hit = scene->Intersect(Ray{ref, ls.wi});
      // 1 % tolerance: near the silhouette pdf ∝ 1/cos θ_light is steep and
      // the re-intersected point differs from the sampled one by rounding.
      if (!hit || !hit->light || std::abs(light.PdfLi(ref, *hit) - ls.pdf) > 1e-2f * ls.pdf)
        ++mismatches;
    }
  }
  double mean = sum / kN, se = std::sqrt((sum2 / kN - mean * mean) / kN);
  EXPECT_NEAR(mean, omega, 4 * se) << "solid angle " << omega;
  EXPECT_LE(mismatches, kN / 16 / 200);
}

TEST(DeltaLights, PointAndSpotFollowTheirClosedForms) {
  PointLight p(Vec3(0, 0, 2), Color(3.f));
  LightSample ls = p.SampleLi(Vec3(0, 0, 0), {});
  EXPECT_TRUE(ls.delta);
  EXPECT_NEAR(ls.radiance.r, 3.f / 4, 1e-6f);
  EXPECT_NEAR(ls.wi.z, 1.f, 1e-6f);
  EXPECT_NEAR(p.Power().g, 12 * kPi, 1e-4f);

  SpotLight spot(Vec3(0), Frame::FromNormal(Vec3(0, 0, 1)), Color(1.f), 20, 10);
  EXPECT_FLOAT_EQ(spot.Falloff(Vec3(0, 0, 1)), 1.f);
  float a15 = 15 * kPi / 180;
  EXPECT_NEAR(spot.Falloff(Vec3(std::sin(a15), 0, std::cos(a15))), 0.5f, 1e-4f);
  float a25 = 25 * kPi / 180;
  EXPECT_EQ(spot.Falloff(Vec3(std::sin(a25), 0, std::cos(a25))), 0.f);

  DirectionalLight sun(Vec3(0, -1, 0), Color(2.f));
  sun.Prepare(Vec3(0), 10);
  LightSample d = sun.SampleLi(Vec3(1, 2, 3), {});
  EXPECT_NEAR(d.wi.y, 1.f, 1e-6f);
  EXPECT_EQ(d.radiance, Color(2.f));
  EXPECT_GT(d.distance, 10.f);
}

TEST(EmissionPdf, MatchesTheWeightsSampleLeReturns) {
  // A path's weight is Le cos / (pdf_pos pdf_dir) with cos on the emitter
  // (1 for the others): PdfLe must give the densities SampleLe drew from,
  // which bdpt's strategy weights rest on. Every light kind, 2000 paths each.
  auto scene = test::LoadXml(test::SceneXml(R"(
    <shape type="sphere"><float name="radius" value="0.5"/>
      <emitter type="area"><rgb name="radiance" value="2, 3, 4"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><translate x="3"/></transform>
      <emitter type="area"><rgb name="radiance" value="5"/></emitter></shape>)",
                                            4, 4, R"(<lookat origin="0,0,-4" target="0,0,0" up="0,1,0"/>)"));
  PointLight point(Vec3(0, 0, 2), Color(3.f));
  SpotLight spot(Vec3(0), Frame::FromNormal(Normalize(Vec3(1, 1, 0))), Color(1.f), 20, 10);
  DirectionalLight sun(Vec3(0, -1, 1), Color(2.f));
  sun.Prepare(Vec3(1), 10);
  ConstantLight sky(Color(0.5f, 1, 2));
  sky.Prepare(Vec3(0), 3);
  EnvironmentMapLight env(SkyImage(), Transform::Rotate(Vec3(1, 0, 0), 30), 2.f);
  env.Prepare(Vec3(0), 3);
  struct Case {
    const Light* light;
    std::function<Color(const EmissionSample&)> le_cos;
  };
  auto area = [](const Light* l) {
    auto* a = static_cast<const AreaLight*>(l);
    return [a](const EmissionSample& e) { return a->radiance() * Dot(e.n, e.d); };
  };
  std::vector<Case> cases = {
      {scene->lights()[0].get(), area(scene->lights()[0].get())},
      {scene->lights()[1].get(), area(scene->lights()[1].get())},
      {&point, [](const EmissionSample&) { return Color(3.f); }},
      {&spot, [&](const EmissionSample& e) { return Color(spot.Falloff(spot.frame().ToLocal(e.d))); }},
      {&sun, [](const EmissionSample&) { return Color(2.f); }},
      {&sky, [](const EmissionSample&) { return Color(0.5f, 1, 2); }},
      {&env, [&](const EmissionSample& e) { return env.Background(e.n); }},
  };
  Sampler s(5, 6, 7, 8);
  for (size_t c = 0; c < cases.size(); ++c) {
    int valid = 0;
    for (int i = 0; i < 2000; ++i) {
      Vec2 u_pos = s.Next2D(), u_dir = s.Next2D();
      EmissionSample e = cases[c].light->SampleLe(u_pos, u_dir);
      if (!e.valid) continue;
      ++valid;
      EmissionPdf pdf = cases[c].light->PdfLe(e.n, e.d);
      ASSERT_GT(pdf.pos, 0) << "light " << c;
      ASSERT_GT(pdf.dir, 0) << "light " << c;
      Color expect = cases[c].le_cos(e), got = e.weight * (pdf.pos * pdf.dir);
      for (int k = 0; k < 3; ++k)
        ASSERT_NEAR(got[k], expect[k], 1e-3f * expect[k] + 1e-5f) << "light " << c << " path " << i;
    }
    EXPECT_GT(valid, 1000) << "light " << c;
  }
  // Outside the spot's cone and below an area light, nothing is emitted.
  EXPECT_EQ(spot.PdfLe({}, Vec3(0, 0, -1)).dir, 0.f);
  EXPECT_EQ(scene->lights()[1]->PdfLe(Vec3(0, 0, 1), Vec3(0, 0, -1)).dir, 0.f);
  EXPECT_TRUE(sun.AtInfinity() && sky.AtInfinity() && !point.AtInfinity());
}

}  // namespace
}  // namespace bdlc
