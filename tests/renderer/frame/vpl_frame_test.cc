// What a VPL frame shares: the adaptation luminance of its pre-pass and
// the clamping constant derived from it.
#include "renderer/frame/vpl_frame.h"

#include <gtest/gtest.h>

#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

// A grey wall lit by a point light; in front of it a black square that,
// with `radiance`, is an emitter facing the camera and lighting nothing.
std::unique_ptr<Scene> WallBehindASquare(const char* radiance) {
  std::string emitter = radiance ? std::string(R"(<emitter type="area"><rgb name="radiance" value=")") +
                                       radiance + R"("/></emitter>)"
                                 : "";
  return test::LoadXml(test::SceneXml(R"(
    <emitter type="point"><point name="position" x="0" y="0" z="1"/>
      <rgb name="intensity" value="10"/></emitter>
    <shape type="rectangle"><transform name="to_world"><scale value="3"/><translate z="-2"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.8"/><translate z="-1"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>)" + emitter + "</shape>",
                                      64, 64, R"(<lookat origin="0,0,4" target="0,0,0" up="0,1,0"/>)", 60));
}

TEST(VplFrame, ADirectlyVisibleEmitterDoesNotRaiseTheAdaptationLuminance) {
  // The square shines 30 / (0.5 · 10 / 9π) ≈ 170× brighter than the wall
  // over a sixth of the image. Emitters are not surfaces to adapt to: the
  // pre-pass measures reflected light only, so L_a stays the wall's (to
  // the pre-pass's noise: its light samples now also pick the square).
  float without = EstimateAdaptationLuminance(*WallBehindASquare(nullptr), 1, -1);
  float with = EstimateAdaptationLuminance(*WallBehindASquare("30"), 1, -1);
  ASSERT_GT(without, 0.03f);  // the wall: 0.5/π · 10/d², d from 3 to 4.6
  ASSERT_LT(without, 0.2f);
  EXPECT_NEAR(with / without, 1.0, 0.1);
}

TEST(VplFrame, ClampFollowsTheAdaptationLuminanceAndSaysWhereItCameFrom) {
  auto scene = WallBehindASquare(nullptr);
  VplFrameSettings s;
  s.vpls = 2000;
  s.seed = 1;
  VplFrame a = PrepareVplFrame(*scene, s);
  EXPECT_EQ(a.adaptation_source, "auto");
  EXPECT_EQ(a.clamp_source, "auto");
  EXPECT_NEAR(a.c_clamp, a.adaptation / (800 * a.vpls.i_avg), 1e-6 * a.c_clamp);
  s.adaptation = 2 * a.adaptation;
  VplFrame b = PrepareVplFrame(*scene, s);
  EXPECT_EQ(b.adaptation_source, "given");
  EXPECT_EQ(b.prepass_seconds, 0);
  EXPECT_NEAR(b.c_clamp, 2 * a.c_clamp, 1e-6 * a.c_clamp);
  s.clamp = kInfinity;
  VplFrame c = PrepareVplFrame(*scene, s);
  EXPECT_EQ(c.clamp_source, "off");
}

TEST(VplFrame, NoReflectedLightMeansNoClampRatherThanABlackImage) {
  // Only an emitter seen directly: the pre-pass finds nothing to adapt to,
  // and a clamp of L_a / (800 I_avg) = 0 would remove every VPL's light.
  auto scene = test::LoadXml(test::SceneXml(R"(
    <shape type="rectangle"><bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
      <emitter type="area"><rgb name="radiance" value="1"/></emitter></shape>)",
                                            8, 8, R"(<lookat origin="0,0,4" target="0,0,0" up="0,1,0"/>)", 30));
  VplFrameSettings s;
  s.vpls = 100;
  s.seed = 1;
  VplFrame f = PrepareVplFrame(*scene, s);
  EXPECT_EQ(f.adaptation, 0.f);
  EXPECT_EQ(f.clamp_source, "unlit");
  EXPECT_TRUE(std::isinf(f.c_clamp));
}

}  // namespace
}  // namespace bdlc
