// Bump and normal maps: the shading frame they give a hit (Scene::Intersect),
// the clamped-frame rule, the frame facing grazing arrivals, and the
// loader's errors.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/image/image_io.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

// A rectangle in the z = 0 plane (uv over [−1, 1]², so ∂p/∂u = (2, 0, 0)
// and ∂p/∂v = (0, 2, 0)), facing +z, with `surface` as its BSDF.
std::unique_ptr<Scene> Plane(const std::string& surface) {
  return test::LoadXml(test::SceneXml(R"(<emitter type="constant"/><shape type="rectangle">)" + surface +
                                          "</shape>",
                                      4, 4, R"(<lookat origin="0,0,3" target="0,0,0" up="0,1,0"/>)", 30));
}

SurfaceHit HitAtCentre(const Scene& scene) {
  auto hit = scene.Intersect(Ray{Vec3(0.01f, 0.02f, 3), Vec3(0, 0, -1)});
  EXPECT_TRUE(hit.has_value());
  return *hit;
}

std::string Ramp() {
  // h(u) = u at texel centres: bilinear lookups are exactly linear.
  static const std::string path = [] {
    Image ramp(64, 4);
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 64; ++x) ramp.at(x, y) = Color((x + 0.5f) / 64);
    std::string p = (test::TempDir("shading_normal") / "ramp.exr").string();
    WriteExr(p, ramp);
    return p;
  }();
  return path;
}

std::string Bump(float scale) {
  return R"(<bsdf type="bumpmap"><float name="scale" value=")" + std::to_string(scale) +
         R"("/><texture type="bitmap"><string name="filename" value=")" + Ramp() +
         R"("/><string name="filter_type" value="bilinear"/></texture><bsdf type="diffuse"/></bsdf>)";
}

TEST(BumpMap, TiltsTheNormalByTheHeightFieldsSlope) {
  // h = s u: the displaced surface's normal is (∂p/∂u + n s) × ∂p/∂v
  // = (2, 0, s) × (0, 2, 0) ∝ (−s, 0, 2).
  for (float s : {0.5f, 1.f, 2.f}) {
    SurfaceHit h = HitAtCentre(*Plane(Bump(s)));
    Vec3 expected = Normalize(Vec3(-s, 0, 2));
    EXPECT_NEAR(h.frame.n.x, expected.x, 1e-3) << s;
    EXPECT_NEAR(h.frame.n.z, expected.z, 1e-3) << s;
    EXPECT_NEAR(h.ng.z, 1, 1e-6) << "the geometric normal stays";
    EXPECT_TRUE(h.perturbed);
    EXPECT_NEAR(h.unperturbed.n.z, 1, 1e-6);
  }
}

TEST(BumpMap, TheClampedFrameTiltsAtMostSixtyDegrees) {
  // s = 100 would tilt it 88.9°; the clamp stops it at 60° in the same plane.
  SurfaceHit h = HitAtCentre(*Plane(Bump(100)));
  EXPECT_NEAR(Dot(h.frame.n, h.ng), 0.5f, 1e-4);
  EXPECT_LT(h.frame.n.x, 0);
  EXPECT_NEAR(h.frame.n.y, 0, 1e-4);
}

TEST(BumpMap, AnArrivalBetweenTheTwoHorizonsShadesWithTheUnbumpedFrame) {
  // Tilted 26.6° toward −x: a view from +x, 10° above the plane, is above
  // the geometric horizon and below the bumped one.
  SurfaceHit h = HitAtCentre(*Plane(Bump(1)));
  Vec3 grazing = Normalize(Vec3(1, 0, std::tan(10 * 3.14159265f / 180)));
  ASSERT_LT(Dot(grazing, h.frame.n), 0);
  SurfaceHit g = h;
  g.FaceFrameTo(grazing);
  EXPECT_NEAR(g.frame.n.z, 1, 1e-6);
  SurfaceHit steep = h;
  steep.FaceFrameTo(Vec3(0, 0, 1));
  EXPECT_NEAR(steep.frame.n.x, h.frame.n.x, 0) << "a direction both frames agree on keeps the bump";
}

TEST(NormalMap, ItsRgbIsTheNormalInTheShadingFrame) {
  // rgb (0.75, 0.5, 0.933): the normal (0.5, 0, 0.866), 30° toward +s = +x.
  // A checkerboard of one colour is a constant texture object.
  SurfaceHit h = HitAtCentre(*Plane(R"(<bsdf type="normalmap"><texture type="checkerboard" name="normalmap">
      <rgb name="color0" value="0.75 0.5 0.9330127"/><rgb name="color1" value="0.75 0.5 0.9330127"/></texture>
      <bsdf type="diffuse"/></bsdf>)"));
  EXPECT_NEAR(h.frame.n.x, 0.5f, 1e-4);
  EXPECT_NEAR(h.frame.n.y, 0, 1e-4);
  EXPECT_NEAR(h.frame.n.z, 0.8660254f, 1e-4);
  // The flat normal (0.5, 0.5, 1) leaves the frame as it was.
  SurfaceHit flat = HitAtCentre(*Plane(R"(<bsdf type="normalmap"><texture type="checkerboard">
      <rgb name="color0" value="0.5 0.5 1"/><rgb name="color1" value="0.5 0.5 1"/></texture>
      <bsdf type="diffuse"/></bsdf>)"));
  EXPECT_NEAR(flat.frame.n.z, 1, 1e-6);
}

TEST(BumpMap, WrappersAreTheSurfacesOwnAndNeedWhatTheyWrap) {
  auto expect_error = [](const std::string& surface, const std::string& words) {
    try {
      Plane(surface);
      ADD_FAILURE() << "accepted: " << surface;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  expect_error(R"(<bsdf type="twosided">)" + Bump(1) + "</bsdf>", "must be a shape's own BSDF");
  expect_error(R"(<bsdf type="bumpmap"><bsdf type="diffuse"/></bsdf>)", "needs one texture");
  expect_error(R"(<bsdf type="bumpmap"><texture type="checkerboard"/></bsdf>)", "needs one nested BSDF");
  expect_error(R"(<bsdf type="bumpmap"><texture type="checkerboard"/>)" + Bump(1) + "</bsdf>",
               "inside a bump or normal map");
  // A mask and a bump map together are fine, in either order.
  EXPECT_TRUE(Plane(R"(<bsdf type="mask"><float name="opacity" value="1"/>)" + Bump(1) + "</bsdf>")
                  ->shapes()[0].shading_normal);
}

}  // namespace
}  // namespace bdlc
