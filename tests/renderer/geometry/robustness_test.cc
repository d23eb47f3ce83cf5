// Ray spawning is scale invariant: the same box rendered at 1e-3, 1 and 1e5
// scene units gives the same image (no self-intersection acne, no leaks),
// including geometry that lies on coordinate planes through the origin.
#include <gtest/gtest.h>

#include "renderer/core/rng.h"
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

// A sphere of centre (0, 0, −radius), so its top touches the origin, with
// `inside` in its element and `beside` after it.
std::unique_ptr<Scene> SphereUnderTheOrigin(float radius, const std::string& inside, const std::string& beside) {
  std::string r = std::to_string(radius);
  return test::LoadXml(test::SceneXml(R"(<shape type="sphere"><point name="center" x="0" y="0" z="-)" + r +
                                          R"("/><float name="radius" value=")" + r + R"("/>)" + inside +
                                          "</shape>" + beside,
                                      4, 4, R"(<lookat origin="0, 0, 3" target="0, 0, 0" up="0, 1, 0"/>)"));
}

TEST(Robustness, RaysSpawnedOnASphereDoNotHitItAgainWhereItsCentreIsFar) {
  // Spheres of centre (0, 0, −R) seen at their top, where p = c + R n has
  // coordinates near 0 but rounding at the scale of R. A ray that goes on
  // from a hit, through the surface or back off it, meets the sphere next
  // across its inside (≥ R/10 away for these directions) or not at all.
  for (float radius : {0.5f, 1e3f}) {
    SCOPED_TRACE("radius " + std::to_string(radius));
    auto scene = SphereUnderTheOrigin(radius, "", R"(<emitter type="constant"/>)");
    ASSERT_TRUE(scene);
    Sampler s(4, 0, 0, 0);
    int again = 0, hits = 0;
    for (int i = 0; i < 20000; ++i) {
      // From above, within 1 % of R of the top, steeply down.
      Vec3 target((s.Next1D() - 0.5f) * 0.02f * radius, (s.Next1D() - 0.5f) * 0.02f * radius, 0);
      Vec3 origin = target + Vec3(s.Next1D() - 0.5f, s.Next1D() - 0.5f, 2) * (0.1f * radius);
      std::optional<SurfaceHit> hit = scene->Intersect(Ray{origin, target - origin});
      if (!hit) continue;
      ++hits;
      Vec3 down = Normalize(target - origin);
      for (const Vec3& d : {down, Vec3(-down.x, -down.y, -down.z)}) {
        std::optional<SurfaceHit> next = scene->Intersect(hit->SpawnRay(d));
        if (next && Length(next->p - hit->p) < 0.1f * radius) ++again;
      }
    }
    EXPECT_GT(hits, 19000);
    EXPECT_EQ(again, 0);
  }
}

TEST(Robustness, LightPathsLeaveASphereLightWhoseCentreIsFar) {
  // The same spheres as an area light, alone: a ray emitted from a sampled
  // point (SampleLe) leaves the convex surface outward and meets nothing.
  for (float radius : {0.5f, 1e3f}) {
    SCOPED_TRACE("radius " + std::to_string(radius));
    auto scene = SphereUnderTheOrigin(radius, R"(<emitter type="area"><rgb name="radiance" value="1"/></emitter>)", "");
    ASSERT_TRUE(scene);
    ASSERT_EQ(scene->lights().size(), 1u);
    Sampler s(5, 0, 0, 0);
    int again = 0, emitted = 0;
    for (int i = 0; i < 40000; ++i) {
      EmissionSample e = scene->lights()[0]->SampleLe(s.Next2D(), s.Next2D());
      if (e.weight.IsBlack()) continue;
      ++emitted;
      again += bool(scene->Intersect(Ray{OffsetRayOrigin(e.p, e.p_error, e.n, e.d), e.d}));
    }
    EXPECT_GT(emitted, 39000);
    EXPECT_EQ(again, 0);
  }
}

}  // namespace
}  // namespace bdlc
