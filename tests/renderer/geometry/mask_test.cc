// Alpha masks: a masked surface stops rays as often as its opacity, camera
// and shadow rays agree (one ray, one answer), a textured opacity is read at
// the hit's uv, and masks are refused where they cannot mean anything.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <stb_image_write.h>

#include "renderer/core/error.h"
#include "renderer/core/rng.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

// A 2 × 2 square at z = 0 facing the camera at z = 3, behind it nothing.
std::string Square(const std::string& bsdf) {
  return test::SceneXml(R"(<shape type="rectangle"><transform name="to_world"><rotate y="1" angle="180"/></transform>)" +
                            bsdf + "</shape><emitter type=\"constant\"/>",
                        8, 8, R"(<lookat origin="0,0,3" target="0,0,0" up="0,1,0"/>)");
}

// Rays from random points near the camera toward random points on the square.
Ray RandomRay(Sampler& s, float x_lo = -1, float x_hi = 1) {
  Vec2 a = s.Next2D(), b = s.Next2D();
  Vec3 o(a.x - 0.5f, a.y - 0.5f, 3), target(x_lo + (x_hi - x_lo) * b.x, 2 * b.y - 1, 0);
  return Ray{o, target - o};
}

TEST(Mask, StopsRaysAsOftenAsItsOpacityAndShadowRaysAgree) {
  for (float opacity : {0.f, 0.3f, 0.75f, 1.f}) {
    auto scene = test::LoadXml(Square(R"(<bsdf type="mask"><float name="opacity" value=")" +
                                      std::to_string(opacity) + R"("/><bsdf type="diffuse"/></bsdf>)"));
    Sampler s(1, 2, uint64_t(opacity * 100), 0);
    const int n = 20000;
    int stopped = 0, occluded = 0, disagree = 0, changed = 0;
    for (int i = 0; i < n; ++i) {
      Ray r = RandomRay(s);
      bool hit = scene->Intersect(r).has_value(), blocked = scene->Occluded(r);
      stopped += hit, occluded += blocked, disagree += hit != blocked;
      changed += scene->Intersect(r).has_value() != hit;
    }
    double sigma = std::sqrt(opacity * (1 - opacity) / n);
    EXPECT_NEAR(double(stopped) / n, opacity, 4 * sigma + 1e-9) << "opacity " << opacity;
    EXPECT_EQ(disagree, 0) << "a camera ray and a shadow ray along one line see the same mask";
    EXPECT_EQ(changed, 0) << "the same ray, the same answer";
    EXPECT_EQ(occluded, stopped);
  }
}

TEST(Mask, ATexturedOpacityIsReadAtTheHit) {
  // Left half of the texture transparent, right half opaque. The square is
  // turned about y, so texture u = 0 lies at x = +1.
  fs::path dir = test::TempDir("mask");
  std::vector<uint8_t> alpha(16 * 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 16; ++x) alpha[size_t(y * 16 + x)] = x < 8 ? 0 : 255;
  ASSERT_TRUE(stbi_write_png((dir / "a.png").string().c_str(), 16, 4, 1, alpha.data(), 16));
  std::ofstream(dir / "s.xml") << Square(R"(<bsdf type="mask"><texture type="bitmap" name="opacity">
      <string name="filename" value="a.png"/><boolean name="raw" value="true"/><string name="filter_type" value="nearest"/>
      </texture><bsdf type="diffuse"/></bsdf>)");
  auto scene = LoadScene((dir / "s.xml").string());
  scene->Finalize();
  Sampler s(3, 4, 5, 6);
  int through_u_low = 0, stopped_u_high = 0;
  for (int i = 0; i < 2000; ++i) {
    through_u_low += !scene->Intersect(RandomRay(s, 0.05f, 0.95f)).has_value();
    stopped_u_high += scene->Intersect(RandomRay(s, -0.95f, -0.05f)).has_value();
  }
  EXPECT_EQ(through_u_low, 2000);
  EXPECT_EQ(stopped_u_high, 2000);
  fs::remove_all(dir);
}

TEST(Mask, IsRefusedOnEmittersSpheresAndInsideOtherBsdfs) {
  auto error = [](const std::string& xml) {
    try {
      test::LoadXml(xml);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string emitter = error(test::SceneXml(R"(<shape type="rectangle">
      <bsdf type="mask"><bsdf type="diffuse"/></bsdf>
      <emitter type="area"><rgb name="radiance" value="1"/></emitter></shape>)",
                                             8, 8, R"(<lookat origin="0,0,3" target="0,0,0" up="0,1,0"/>)"));
  EXPECT_NE(emitter.find("an emitter on a masked shape"), std::string::npos) << emitter;
  EXPECT_NE(emitter.find(":14"), std::string::npos) << "the emitter's line: " << emitter;
  std::string sphere = error(test::SceneXml(R"(<shape type="sphere"><bsdf type="mask"><bsdf type="diffuse"/></bsdf></shape>)",
                                            8, 8, R"(<lookat origin="0,0,3" target="0,0,0" up="0,1,0"/>)"));
  EXPECT_NE(sphere.find("a mask on a sphere"), std::string::npos) << sphere;
  std::string inside = error(test::SceneXml(R"(<shape type="rectangle"><bsdf type="twosided">
      <bsdf type="mask"><bsdf type="diffuse"/></bsdf></bsdf></shape>)",
                                            8, 8, R"(<lookat origin="0,0,3" target="0,0,0" up="0,1,0"/>)"));
  EXPECT_NE(inside.find("a mask must be a shape's own BSDF"), std::string::npos) << inside;
}

}  // namespace
}  // namespace bdlc
