// Subsurface scattering (ALGORITHM.md §6) through each method against
// closed forms: under a uniform sky of radiance 1, a flat slab of albedo A
// (η = 1) reflects A; with η ≠ 1 the boundary adds F_r and the segment
// F_t · A; a sphere of radius R reflects the profile's mass within 2R (the
// area of a sphere within chord distance r of a point is π r², as on the
// plane: Archimedes), whatever its size against the radius.
#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "renderer/image/metrics.h"
#include "renderer/materials/fresnel.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

using test::LoadXml;
using test::PixelStats;
using test::RenderPt;
using test::SceneXml;

constexpr char kSky[] = R"(<emitter type="constant"><rgb name="radiance" value="1"/></emitter>)";

std::string Material(const std::string& albedo, const std::string& radius, const std::string& extra = "") {
  return fmt::format(R"(<bsdf type="subsurface"><rgb name="albedo" value="{}"/><rgb name="radius" value="{}"/>{}</bsdf>)",
                     albedo, radius, extra);
}

// A slab 100 wide and 10 thick, its top at z = 5, seen from above around
// its centre (the camera's rays within 4° of the normal).
std::unique_ptr<Scene> Slab(const std::string& material) {
  return LoadXml(SceneXml(std::string(kSky) + R"(<shape type="cube"><transform name="to_world">
      <scale x="50" y="50" z="5"/></transform>)" + material + "</shape>",
                          16, 16, R"(<lookat origin="0,0,9" target="0,0,0" up="0,1,0"/>)", 8));
}

// A sphere of radius R about the origin filling the image.
std::unique_ptr<Scene> Ball(float radius, const std::string& material) {
  return LoadXml(SceneXml(std::string(kSky) + fmt::format(R"(<shape type="sphere"><float name="radius" value="{}"/>)",
                                                          radius) + material + "</shape>",
                          16, 16, fmt::format(R"(<lookat origin="0,0,{}" target="0,0,0" up="0,1,0"/>)", 4 * radius),
                          20));
}

void ExpectChannels(const Image& img, const Color& expected, const char* what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(CountNonFinite(img), 0u);
  for (int c = 0; c < 3; ++c) {
    test::Stats st = PixelStats(img, c);
    EXPECT_NEAR(st.mean, expected[c], 4 * st.stderr_mean + 1e-4) << "channel " << c;
    EXPECT_NEAR(st.mean, expected[c], 0.01 * expected[c]) << "channel " << c << " beyond 1 %";
  }
}

PathTracerSettings Pt(int spp, uint64_t seed) { return {.spp = spp, .max_depth = -1, .rr_depth = 5, .seed = seed}; }

// The Burley profile's mass beyond r: ¼ e^{−r/d} + ¾ e^{−r/3d}; the exponential's e^{−x}(1 + x).
double BurleyTail(double r, double d) { return 0.25 * std::exp(-r / d) + 0.75 * std::exp(-r / (3 * d)); }
double ExponentialTail(double r, double l) { return std::exp(-r / l) * (1 + r / l); }

TEST(SubsurfacePt, FlatSlabReflectsItsAlbedo) {
  ExpectChannels(RenderPt(*Slab(Material("1", "0.05")), Pt(256, 1)), Color(1.f), "albedo 1, burley");
  ExpectChannels(RenderPt(*Slab(Material("0.5", "0.05")), Pt(256, 2)), Color(0.5f), "albedo 0.5, burley");
  ExpectChannels(RenderPt(*Slab(Material("1, 0.5, 0.25", "0.02, 0.05, 0.2",
                                         R"(<string name="profile" value="exponential"/>)")),
                          Pt(256, 3)),
                 Color(1.f, 0.5f, 0.25f), "rgb albedo and radii, exponential");
}

TEST(SubsurfacePt, ADielectricBoundaryReflectsFresnelAndTransmitsTheRest) {
  // At η = 1.5: F_r(cos θ) specularly (the sky), F_t(cos θ) · A through the segment.
  ExpectChannels(RenderPt(*Slab(Material("1", "0.05", R"(<float name="eta" value="1.5"/>)")), Pt(256, 4)),
                 Color(1.f), "albedo 1, eta 1.5");
  // The camera's rays are within 4° of the normal, where F_r = 0.0400 to 4e-5.
  float fr = FresnelDielectric(1, 1.5f);
  ExpectChannels(RenderPt(*Slab(Material("0.5", "0.05", R"(<float name="eta" value="1.5"/>)")), Pt(256, 5)),
                 Color(fr + (1 - fr) * 0.5f), "albedo 0.5, eta 1.5");
  ExpectChannels(RenderPt(*Slab(Material("0.5", "0.05", R"(<float name="eta" value="2.5"/>)")), Pt(256, 6)),
                 Color(FresnelDielectric(1, 2.5f) + (1 - FresnelDielectric(1, 2.5f)) * 0.5f), "albedo 0.5, eta 2.5");
}

TEST(SubsurfacePt, ASphereReflectsTheProfilesMassWithinItsDiameter) {
  // Chords through a sphere meet it twice or not at all: both exits count.
  for (float d : {0.1f, 1.f, 3.f}) {
    ExpectChannels(RenderPt(*Ball(1, Material("1", fmt::format("{}", d))), Pt(256, 7)),
                   Color(float(1 - BurleyTail(2, d))), fmt::format("burley, d = {} R", d).c_str());
  }
  ExpectChannels(RenderPt(*Ball(1, Material("1", "0.5", R"(<string name="profile" value="exponential"/>)")),
                          Pt(256, 8)),
                 Color(float(1 - ExponentialTail(2, 0.5))), "exponential, ℓ = R / 2");
}

TEST(SubsurfacePt, ExtremeRadiiStayFinite) {
  // 10⁻⁶ and 10³ of the object: nearly all light leaves where it entered,
  // or nearly none is found again (the sphere holds 1 − ¾e^{−2/3000} ≈ 0.0002 of Burley's mass).
  ExpectChannels(RenderPt(*Ball(1, Material("1", "1e-6")), Pt(64, 9)), Color(float(1 - BurleyTail(2, 1e-6))),
                 "d = 1e-6 R");
  Image far = RenderPt(*Ball(1, Material("1", "1e3")), Pt(64, 10));
  EXPECT_EQ(CountNonFinite(far), 0u);
  EXPECT_NEAR(PixelStats(far).mean, 1 - BurleyTail(2, 1e3), 2e-3);
}

}  // namespace
}  // namespace bdlc
