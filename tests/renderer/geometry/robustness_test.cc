// Ray spawning is scale invariant: the same box rendered at 1e-3, 1 and 1e5
// scene units gives the same image (no self-intersection acne, no leaks),
// including geometry that lies on coordinate planes through the origin.
#include <gtest/gtest.h>

#include "renderer/image/metrics.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

std::unique_ptr<Scene> Box(float scale) {
  // Unit box [0,1]³ with its floor on z = 0 and walls on x = 0 and y = 0,
  // a sphere and a small light, all scaled by `scale`.
  std::string s = std::to_string(scale);
  std::string body = R"(
    <bsdf type="diffuse" id="w"><rgb name="reflectance" value="0.7"/></bsdf>
    <shape type="cube"><transform name="to_world"><scale value="0.5"/><translate x="0.5" y="0.5" z="0.5"/>
      <scale value=")" + s + R"("/></transform><boolean name="flip_normals" value="true"/><ref id="w"/></shape>
    <shape type="sphere"><point name="center" x=")" + std::to_string(0.35f * scale) + R"(" y=")" +
                     std::to_string(0.5f * scale) + R"(" z=")" + std::to_string(0.2f * scale) +
                     R"("/><float name="radius" value=")" + std::to_string(0.2f * scale) + R"("/>
      <bsdf type="roughconductor"><float name="alpha" value="0.2"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.1"/><rotate x="1" angle="180"/>
      <translate x="0.5" y="0.5" z="0.999"/><scale value=")" + s + R"("/></transform>
      <emitter type="area"><rgb name="radiance" value="20"/></emitter></shape>)";
  std::string cam = "<lookat origin=\"" + std::to_string(0.5f * scale) + "," +
                    std::to_string(0.02f * scale) + "," + std::to_string(0.6f * scale) +
                    "\" target=\"" + std::to_string(0.5f * scale) + "," + std::to_string(1.f * scale) +
                    "," + std::to_string(0.4f * scale) + "\" up=\"0,0,1\"/>";
  std::string near = "<float name=\"near_clip\" value=\"" + std::to_string(1e-3f * scale) + "\"/>";
  return test::LoadXml(test::SceneXml(body, 32, 32, cam, 80, near));
}

TEST(Robustness, ImageDoesNotDependOnSceneScale) {
  PathTracerSettings s{.spp = 32, .max_depth = 4, .rr_depth = 5, .seed = 9};
  Image ref = test::RenderPt(*Box(1), s);
  ASSERT_EQ(CountNonFinite(ref), 0u);
  double ref_mean = MeanLuminance(ref);
  ASSERT_GT(ref_mean, 0.05);
  for (float scale : {1e-3f, 1e5f}) {
    SCOPED_TRACE("scale " + std::to_string(scale));
    Image img = test::RenderPt(*Box(scale), s);
    ASSERT_EQ(CountNonFinite(img), 0u);
    ImageMetrics m = CompareImages(img, ref);
    // Same seeds, same paths up to rounding: nearly identical images. Acne
    // would darken (energy ratio < 1), leaks brighten a corner.
    EXPECT_NEAR(m.energy_ratio, 1.0, 0.01);
    EXPECT_LT(m.rel_mse, 2e-3);
  }
}

}  // namespace
}  // namespace bdlc
