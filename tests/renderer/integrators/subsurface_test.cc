// Subsurface scattering (ALGORITHM.md §6) through each method against
// closed forms: under a uniform sky of radiance 1, a flat slab of albedo A
// (η = 1) reflects A; with η ≠ 1 the boundary adds F_r and the segment
// F_t · A; a sphere of radius R reflects the profile's mass within 2R (the
// area of a sphere within chord distance r of a point is π r², as on the
// plane: Archimedes), whatever its size against the radius.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "renderer/image/metrics.h"
#include "renderer/integrators/bidir_path_tracer.h"
#include "renderer/integrators/vpl_exhaustive.h"
#include "renderer/integrators/vpl_lightcuts.h"
#include "renderer/frame/vpl_frame.h"
#include "tests/support/cut_methods.h"
#include "renderer/vpl/vpl_pass.h"
#include "renderer/materials/fresnel.h"
#include "renderer/render/render_image.h"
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

// Each quadrant's mean over its 5 × 5 pixels farthest from the centre
// lines of a 16² image, sorted.
std::vector<double> QuadrantMeans(const Image& img) {
  std::vector<double> means;
  for (int qy = 0; qy < 2; ++qy)
    for (int qx = 0; qx < 2; ++qx) {
      double sum = 0;
      for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 5; ++x) sum += img.at(qx ? 11 + x : x, qy ? 11 + y : y).Average();
      means.push_back(sum / 25);
    }
  std::sort(means.begin(), means.end());
  return means;
}

TEST(SubsurfaceTextures, ATexturedAlbedoIsReadWhereLightEntersAndLeaves) {
  // A checkerboard albedo (1 and 0.25; the view's centre is a corner of
  // four squares, each ~0.6 wide in view) with d = 0.004: away from the
  // squares' edges both ends read one texel, and each square reflects its
  // own albedo, in pt and in bdlc (VPLs at entries and exits, VPSs at
  // exits; 64 eye paths of 4 exits, since the exit's miss chance of ½ is
  // the estimate's main noise). Measured: pt 0.245, 0.254, 1.007, 1.012;
  // bdlc 0.245, 0.255, 1.014, 1.016 (eye seeds 2, 3: within 0.02); reading
  // A where √A belongs at each end gives 0.06 on the dark squares.
  auto scene = Slab(R"(<bsdf type="subsurface"><texture type="checkerboard" name="albedo">
      <rgb name="color0" value="1"/><rgb name="color1" value="0.25"/></texture>
      <rgb name="radius" value="0.004"/></bsdf>)");
  Image pt = RenderPt(*scene, Pt(256, 4));
  VplFrame f = PrepareVplFrame(*scene, {.vpls = 40000, .seed = 4});
  VplRenderSettings r = test::CutSettings(f, 64, true);
  r.subsurface_exits = 4;
  Image bdlc = test::RenderCuts(*scene, f, r);
  for (const auto& [name, img] : {std::pair<const char*, const Image*>{"pt", &pt}, {"bdlc", &bdlc}}) {
    SCOPED_TRACE(name);
    ASSERT_EQ(CountNonFinite(*img), 0u);
    std::vector<double> m = QuadrantMeans(*img);
    RecordProperty(std::string(name) + "_quadrants",
                   fmt::format("{:.4f} {:.4f} {:.4f} {:.4f}", m[0], m[1], m[2], m[3]));
    EXPECT_NEAR(m[0], 0.25, 0.01);
    EXPECT_NEAR(m[1], 0.25, 0.01);
    EXPECT_NEAR(m[2], 1.0, 0.02);
    EXPECT_NEAR(m[3], 1.0, 0.02);
  }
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

TEST(SubsurfacePt, AnOpenMeshLosesTheProfileMassThatFallsOffIt) {
  // An open mesh is allowed: light enters and leaves on the side it
  // arrives from, and what the profile would carry beyond the mesh's edge
  // is lost. A single-sided 2 × 2 rectangle (Burley, d = 0.1) under the
  // sky, seen straight on with every pixel on it, reflects the mean over
  // the square of the profile mass that lands on the square: 0.854 by
  // quadrature at the pixel centres (0.8516 by Monte Carlo over the
  // square; measured 0.8523; a closed slab reflects 1).
  auto scene = LoadXml(SceneXml(std::string(kSky) + "<shape type=\"rectangle\">" + Material("1", "0.1") + "</shape>",
                                32, 32, R"(<lookat origin="0,0,5" target="0,0,0" up="0,1,0"/>)",
                                float(2 * std::atan(0.2) * 180 / kPi)));
  // The radii at 256 quantiles of Burley's radial distribution, 64 angles,
  // from each pixel's point on the square.
  constexpr double d = 0.1;
  std::vector<double> radii;
  for (int i = 0; i < 256; ++i) {
    double u = (i + 0.5) / 256, lo = 0, hi = 200 * d;
    for (int k = 0; k < 60; ++k) {
      double m = 0.5 * (lo + hi);
      (1 - BurleyTail(m, d) < u ? lo : hi) = m;
    }
    radii.push_back(lo);
  }
  double expected = 0;
  for (int py = 0; py < 32; ++py)
    for (int px = 0; px < 32; ++px) {
      double x = -1 + (px + 0.5) / 16, y = -1 + (py + 0.5) / 16;
      int in = 0;
      for (double r : radii)
        for (int a = 0; a < 64; ++a) {
          double phi = 2 * kPi * (a + 0.5) / 64;
          in += std::abs(x + r * std::cos(phi)) <= 1 && std::abs(y + r * std::sin(phi)) <= 1;
        }
      expected += in / (256.0 * 64 * 32 * 32);
    }
  Image img = RenderPt(*scene, Pt(256, 12));
  ASSERT_EQ(CountNonFinite(img), 0u);
  test::Stats st = PixelStats(img, 1);
  RecordProperty("energy", std::to_string(st.mean));
  EXPECT_NEAR(st.mean, expected, 4 * st.stderr_mean + 0.005);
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

Image RenderBdpt(const Scene& scene, int spp, uint64_t seed) {
  BidirPathTracer bdpt(scene, {.spp = spp, .max_depth = -1, .rr_depth = 5, .seed = seed});
  return RenderImage(bdpt, scene.camera().width(), scene.camera().height(), 8, 0, nullptr);
}

// bdpt samples the same paths through subsurface segments on both subpaths
// (the light enters where it lands and leaves where an exit is found); the
// weights sum to one, so its images match the closed forms as pt's do.
TEST(SubsurfaceBdpt, FlatSlabReflectsItsAlbedo) {
  ExpectChannels(RenderBdpt(*Slab(Material("1", "0.05")), 128, 11), Color(1.f), "albedo 1, burley");
  ExpectChannels(RenderBdpt(*Slab(Material("1, 0.5, 0.25", "0.02, 0.05, 0.2",
                                           R"(<string name="profile" value="exponential"/>)")),
                            128, 12),
                 Color(1.f, 0.5f, 0.25f), "rgb albedo and radii, exponential");
  float fr = FresnelDielectric(1, 1.5f);
  ExpectChannels(RenderBdpt(*Slab(Material("0.5", "0.05", R"(<float name="eta" value="1.5"/>)")), 128, 13),
                 Color(fr + (1 - fr) * 0.5f), "albedo 0.5, eta 1.5");
}

TEST(SubsurfaceBdpt, ASphereReflectsTheProfilesMassWithinItsDiameter) {
  for (float d : {0.1f, 1.f}) {
    ExpectChannels(RenderBdpt(*Ball(1, Material("1", fmt::format("{}", d))), 1024, 14),
                   Color(float(1 - BurleyTail(2, d))), fmt::format("burley, d = {} R", d).c_str());
  }
}

// A floor and back wall around three subsurface spheres — milky (burley,
// η 1.4), small against its radius (exponential, d = its size) and RGB
// jade-like (η 1) — and a diffuse one, lit by `light`.
std::unique_ptr<Scene> LitSubsurfaceRoom(const std::string& light, int res) {
  return LoadXml(SceneXml(R"(
    <shape type="rectangle"><transform name="to_world"><rotate x="1" angle="-90"/><translate y="-1"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><translate z="-1"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.5, 0.4"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="0.45" y="-0.6" z="-0.3"/><float name="radius" value="0.4"/>)" +
                              Material("0.9, 0.85, 0.8", "0.1, 0.06, 0.04", R"(<float name="eta" value="1.4"/>)") +
                              R"(</shape>
    <shape type="sphere"><point name="center" x="-0.5" y="-0.8" z="-0.2"/><float name="radius" value="0.2"/>)" +
                              Material("0.8", "0.2", R"(<string name="profile" value="exponential"/>)") + R"(</shape>
    <shape type="sphere"><point name="center" x="-0.1" y="-0.75" z="-0.6"/><float name="radius" value="0.25"/>)" +
                              Material("0.3, 0.8, 0.4", "0.05, 0.2, 0.1") + R"(</shape>
    <shape type="sphere"><point name="center" x="0.3" y="-0.85" z="0.3"/><float name="radius" value="0.15"/>
      <bsdf type="diffuse"/></shape>)" + light,
                          res, res, R"(<lookat origin="0.2,0.1,1.5" target="0,-0.5,-0.5" up="0,1,0"/>)", 60));
}

TEST(SubsurfaceBdpt, MatchesThePathTracerUnderASmallLight) {
  // bdpt at 2 × 256 spp against pt at 2 × 2048: the means agree within
  // 0.5 % plus 4 standard errors — through light subpaths that enter the
  // spheres and eye subpaths joined to them at exits.
  for (const char* light : {R"(<shape type="sphere"><point name="center" x="-0.3" y="0.5" z="0.2"/>
            <float name="radius" value="0.08"/><emitter type="area"><rgb name="radiance" value="30"/></emitter></shape>)",
                            R"(<emitter type="point"><point name="position" x="0.2" y="0.2" z="0.4"/>
            <rgb name="intensity" value="2"/></emitter>)"}) {
    SCOPED_TRACE(light);
    auto scene = LitSubsurfaceRoom(light, 12);
    Image a = RenderBdpt(*scene, 256, 15), b = RenderBdpt(*scene, 256, 16);
    ASSERT_EQ(CountNonFinite(a) + CountNonFinite(b), 0u);
    test::Estimate ref = test::PtEstimate(*scene, 2048, 17), got = test::Combine(a, b);
    ASSERT_GT(ref.mean, 0);
    RecordProperty(light[1] == 's' ? "energy_area" : "energy_point", std::to_string(got.mean / ref.mean));
    EXPECT_NEAR(got.mean / ref.mean, 1, test::Window(ref, got, 0.005))
        << "bdpt " << got.mean << " ± " << got.se << ", pt " << ref.mean << " ± " << ref.se;
  }
}

// A small light behind a translucent wall (4 × 3, 0.1 thick, d = 0.05 at
// most, `extra` material parameters) over a diffuse floor, seen from `eye`
// toward `target` at res².
std::unique_ptr<Scene> LitWall(const std::string& extra, const char* eye, const char* target, int res = 12) {
  return LoadXml(SceneXml(R"(
    <shape type="rectangle"><transform name="to_world"><scale x="2" y="2"/><rotate x="1" angle="-90"/>
      <translate y="-1"/></transform><bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf></shape>
    <shape type="cube"><transform name="to_world"><scale x="2" y="1.5" z="0.05"/><translate y="0.5"/></transform>)" +
                              Material("0.95, 0.9, 0.8", "0.05, 0.03, 0.02", extra) + R"(</shape>
    <shape type="sphere"><point name="center" x="0" y="0" z="-1"/><float name="radius" value="0.1"/>
      <emitter type="area"><rgb name="radiance" value="50"/></emitter></shape>)",
                          res, res, fmt::format(R"(<lookat origin="{}" target="{}" up="0,1,0"/>)", eye, target), 40));
}

TEST(SubsurfaceBdpt, MatchesThePathTracerWhereAllLightComesThroughASlab) {
  // bdpt at 2 × 1024 spp against pt at 2 × 2048. A small light behind a translucent wall (4 × 3, 0.1 thick, d = 0.05)
  // lights the floor in front of it only through the wall: light subpaths
  // that cross it and are joined to the floor, and eye subpaths from the
  // floor that cross it to the light, sample the same paths, so each
  // needs the other's densities across the subsurface segment right.
  auto scene = LitWall("", "0,0.3,2.5", "0,-1,0.6");
  Image a = RenderBdpt(*scene, 1024, 18), b = RenderBdpt(*scene, 1024, 19);
  ASSERT_EQ(CountNonFinite(a) + CountNonFinite(b), 0u);
  test::Estimate ref = test::PtEstimate(*scene, 2048, 20), got = test::Combine(a, b);
  ASSERT_GT(ref.mean, 0);
  RecordProperty("energy", std::to_string(got.mean / ref.mean));
  EXPECT_NEAR(got.mean / ref.mean, 1, test::Window(ref, got, 0.01))
      << "bdpt " << got.mean << " ± " << got.se << ", pt " << ref.mean << " ± " << ref.se;
}

// Standard VPL rendering summed over every pair, unclamped: a VPS where
// the eye path enters joined to every VPL where light entered the same
// shape by a subsurface segment, and ordinary pairs elsewhere (VPLs at
// exits light the rest of the scene).
Image RenderVplExhaustive(const Scene& scene, int vpls, int eye_paths, uint64_t seed) {
  VplSet set = TraceVpls(scene, {.target_vpls = uint64_t(vpls), .seed = seed});
  VplExhaustive vpl(scene, set, {.eye_paths = eye_paths, .seed = seed,
                                 .weights = {.c_clamp = kInfinity, .c_d = kInfinity}});
  return RenderImage(vpl, scene.camera().width(), scene.camera().height(), 8, 0, nullptr);
}

TEST(SubsurfaceVpl, ExhaustiveSumOfASlabUnderTheSkyIsItsAlbedo) {
  // A slab 4 × 4 × 1 (the view 60 radii from its edges): light enters its
  // top where the sky's VPLs land, 1/16 of them per unit area there.
  auto scene = LoadXml(SceneXml(std::string(kSky) + R"(<shape type="cube"><transform name="to_world">
      <scale x="2" y="2" z="0.5"/></transform>)" +
                                    Material("1, 0.5, 0.25", "0.04, 0.05, 0.03",
                                             R"(<string name="profile" value="exponential"/>)") +
                                    "</shape>",
                                8, 8, R"(<lookat origin="0,0,3" target="0,0,0" up="0,1,0"/>)", 50));
  // The VPLs' positions are the noise: ±2 % for one set of 3·10⁵ over a
  // view of 0.06 of the top (ten seeds: mean 0.996); the view here is
  // half of it, and four sets halve the rest (measured: 1.006, 1.004, 1.010).
  Color sum;
  for (uint64_t seed : {31, 32, 33, 34}) {
    Image img = RenderVplExhaustive(*scene, 300000, 1, seed);
    ASSERT_EQ(CountNonFinite(img), 0u);
    for (int c = 0; c < 3; ++c) sum[c] += float(PixelStats(img, c).mean / 4);
  }
  Color want(1.f, 0.5f, 0.25f);
  RecordProperty("albedo_ratio", std::to_string(sum.r / want.r) + " " + std::to_string(sum.g / want.g) + " " + std::to_string(sum.b / want.b));
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c], want[c], 0.025 * want[c]) << "channel " << c;
}

TEST(SubsurfaceVpl, ExhaustiveSumMatchesThePathTracerThroughALitWall) {
  // The translucent wall of SubsurfaceBdpt: the floor in front is lit by
  // VPLs where light leaves the wall (exits), the wall's own face by
  // subsurface pairs; unclamped, the sum is unbiased.
  auto scene = LitWall(R"(<string name="profile" value="exponential"/>)", "0,0.8,2.5", "0,-0.4,0");
  Image a = RenderVplExhaustive(*scene, 100000, 4, 22), b = RenderVplExhaustive(*scene, 100000, 4, 23);
  ASSERT_EQ(CountNonFinite(a) + CountNonFinite(b), 0u);
  test::Estimate ref = test::PtEstimate(*scene, 4096, 24), got = test::Combine(a, b);
  ASSERT_GT(ref.mean, 0);
  RecordProperty("energy", std::to_string(got.mean / ref.mean));
  // Measured: 0.04389 ± 0.00028 against pt's 0.04357 ± 0.00022 (2 × 8192 spp).
  EXPECT_NEAR(got.mean / ref.mean, 1, test::Window(ref, got, 0.02))
      << "vpl " << got.mean << " ± " << got.se << ", pt " << ref.mean << " ± " << ref.se;
}

TEST(SubsurfaceVpl, LightcutsStayWithinTheirErrorOfTheExhaustiveSum) {
  // The same VPLs (their subsurface entries in a subtree of their own,
  // bounded by T̂ = π g(d_min)), unclamped: per-pixel and per-VPS cuts at
  // 2 % against every pair summed; the image's mean within 1 %.
  auto scene = LitWall(R"(<float name="eta" value="1.3"/>)", "0,0.8,2.5", "0,-0.4,0");
  VplFrame f = PrepareVplFrame(*scene, {.vpls = 50000, .seed = 27, .c_d = kInfinity, .clamp = kInfinity});
  ASSERT_NE(f.tree.subsurface_root(), LightTree::kNone);
  WeightSettings unclamped{.c_clamp = kInfinity, .c_d = kInfinity};
  VplExhaustive exact(*scene, f.vpls, {.eye_paths = 4, .seed = 3, .weights = unclamped});
  Image ref = RenderImage(exact, 12, 12, 4, 0, nullptr);
  for (bool multidimensional : {true, false}) {
    VplLightcutSettings ls;
    ls.render = {.eye_paths = 4, .seed = 3, .weights = unclamped};
    ls.multidimensional = multidimensional;
    VplLightcuts cuts(*scene, f.vpls, f.tree, ls);
    Image img = RenderImage(cuts, 12, 12, 4, 0, nullptr);
    ASSERT_EQ(CountNonFinite(img), 0u);
    ImageMetrics m = CompareImages(img, ref);
    RecordProperty(multidimensional ? "energy_pixel_cut" : "energy_vps_cut", std::to_string(m.energy_ratio));
    EXPECT_NEAR(m.energy_ratio, 1, 0.01) << (multidimensional ? "per pixel" : "per VPS");
  }
}

TEST(SubsurfaceVpl, NearlyCoincidentEntriesGiveFiniteClampedPairs) {
  // A VPS and an entry VPL 10⁻⁶ apart (and at the same point) on one
  // sphere, for radii 10⁻⁶ to 10³ of it: Burley's g ~ 1/r is held at
  // 10⁻⁶ d, so T stays finite; the clamp caps the pair; a coincident pair
  // carries nothing rather than NaN.
  for (const char* radius : {"1e-6", "0.01", "1e3"}) {
    SCOPED_TRACE(radius);
    auto scene = Ball(1, Material("0.8", radius, R"(<float name="eta" value="2.5"/>)"));
    Ray r = scene->camera().GenerateRay(Vec2(8, 8), {});
    std::optional<SurfaceHit> hit = scene->Intersect(r);
    ASSERT_TRUE(hit);
    const SubsurfaceMaterial* m = AsSubsurface(hit->bsdf);
    ASSERT_NE(m, nullptr);
    Vec3 wo = hit->frame.ToLocal(-r.d);
    float alpha = m->EndWeight(wo.z, {}).Max();
    Vps vps{*hit, wo, Color(alpha), alpha};
    for (float gap : {1e-6f, 0.f}) {
      Vpl v;
      v.kind = VplKind::kSubsurfaceEntry;
      v.p = hit->p + hit->frame.s * gap;
      v.n = hit->frame.n;
      v.ng = hit->ng;
      v.I = Color(1.f);
      v.index = hit->shape;
      PairTerms t = EvaluatePair(*scene, vps, v);
      if (gap == 0) {
        EXPECT_FALSE(t.valid);
        continue;
      }
      ASSERT_TRUE(t.valid);
      EXPECT_TRUE(std::isfinite(t.T) && t.T > 0) << t.T;
      EXPECT_TRUE((t.M * t.D * t.T).IsFinite());
      double w = PairWeight(*scene, vps, v, t, {.c_clamp = 10, .c_d = 1});
      EXPECT_TRUE(std::isfinite(w));
      EXPECT_LE(w * WeightScalar(t.M * t.D) * t.T, 10 * 1.0001);
    }
  }
}

TEST(SubsurfaceBdlc, RealPathsThroughSubsurfaceSegmentsWeighAtMostOneAndTechniquesAgree) {
  // Eye paths of the subsurface room, each closed by an emitter VPL:
  // technique j is the real VPS at x_j with the VPL the light pass would
  // store at x_{j+1} — an entry VPL where the eye path left a material (the
  // pair a subsurface segment), an exit VPL where it entered one. Every
  // technique's w_j is what technique j + 1 recomputes and what the
  // one-loop reference gives, with T = max π g on subsurface segments; Σ w ≤ 1.
  auto scene = LitSubsurfaceRoom(R"(<shape type="rectangle"><transform name="to_world"><scale value="0.3"/>
      <rotate x="1" angle="90"/><translate y="0.9"/></transform>
      <emitter type="area"><rgb name="radiance" value="8"/></emitter></shape>)", 32);
  VplFrame f = PrepareVplFrame(*scene, {.vpls = 4000, .seed = 7});
  std::vector<const Vpl*> emitters = test::EmitterVpls(f);
  ASSERT_GT(emitters.size(), 100u);
  WeightSettings ws{.c_clamp = 0.05, .c_d = 1};
  EyePathSettings eye{.max_depth = -1, .bidirectional = true, .weights = ws, .prune = false};
  int paths = 0, through = 0, later_weight = 0;
  double worst_sum = 0, worst_mismatch = 0;
  for (uint64_t e = 0; e < 20000; ++e) {
    std::vector<Vps> chain = test::EyeChain(*scene, e, 32, eye);
    if (chain.empty()) continue;
    test::ClosedPath closed = test::WeighClosedPath(*scene, chain, *emitters[Mix64(e) % emitters.size()], ws);
    if (!closed.valid) continue;
    ++paths;
    for (const PairTerms& t : closed.terms) through += t.subsurface;
    worst_sum = std::max(worst_sum, test::ExpectTechniquesAgree(closed, e, &later_weight, &worst_mismatch));
  }
  RecordProperty("paths", paths);
  RecordProperty("subsurface_pairs", through);
  RecordProperty("worst_sum", fmt::format("{:.17g}", worst_sum));
  RecordProperty("worst_relative_mismatch", fmt::format("{:.3g}", worst_mismatch));
  EXPECT_GT(paths, 3000);
  EXPECT_GT(through, 300) << "paths must cross subsurface segments";
  EXPECT_GT(later_weight, 300);
}

// A milky sphere (Burley, η 1.4) of radius 1 on a diffuse floor under the
// sky, filling most of a 24² image.
std::unique_ptr<Scene> MilkySphereOnAFloor() {
  return LoadXml(SceneXml(std::string(kSky) + R"(
    <shape type="sphere"><float name="radius" value="1"/>)" +
                          Material("0.9, 0.6, 0.3", "0.3, 0.1, 0.05", R"(<float name="eta" value="1.4"/>)") +
                          R"(</shape>
    <shape type="rectangle"><transform name="to_world"><scale value="5"/><translate z="-1"/></transform>
      <bsdf type="diffuse"/></shape>)",
                          24, 24, R"(<lookat origin="0,0,4" target="0,0,0" up="0,1,0"/>)", 30));
}

TEST(SubsurfaceBdlc, RecoversTheEnergyVplClampsAway) {
  // A milky sphere (Burley, η 1.4) on a diffuse floor under the sky: at the
  // default clamp vpl keeps about a third of the sphere's light (the
  // profile's peak is clamped, as the paper says); bdlc gives the clamped
  // remainder to eye paths that go under the surface and meet VPLs at
  // their exits, bdlc-kk too. Measured (24², 4·10⁴ VPLs, 8 eye paths):
  // vpl 0.31, bdlc 1.01, bdlc-kk 1.01 of pt.
  auto scene = MilkySphereOnAFloor();
  VplFrame f = PrepareVplFrame(*scene, {.vpls = 40000, .seed = 2});
  Image pt = test::RenderPt(*scene, {.spp = 512, .max_depth = -1, .rr_depth = 5, .seed = 2});
  double energy[3];
  for (int k = 0; k < 3; ++k) {
    const test::CutMethod& m = test::kCutMethods[k];
    Image img = test::RenderCuts(*scene, f, test::CutSettings(f, 8, m.bidirectional, m.kk));
    ASSERT_EQ(CountNonFinite(img), 0u) << m.name;
    energy[k] = CompareImages(img, pt).energy_ratio;
    RecordProperty(std::string(m.name) + "_energy", std::to_string(energy[k]));
  }
  EXPECT_LT(energy[0], 0.6) << "vpl clamps the subsurface pairs";
  EXPECT_NEAR(energy[1], 1, 0.03) << "bdlc";
  EXPECT_NEAR(energy[2], 1, 0.03) << "bdlc-kk";
}

TEST(SubsurfaceBdlc, MoreExitsPerEntryKeepTheEnergyAndLowerTheNoise) {
  // subsurface_exits = k: k exits where an eye path goes under the
  // surface, each a VPS with 1/k of the segment's weight, the path going
  // on from one. Unbiased: the milky sphere's energy stays pt's; the exit's
  // variance is the sphere's largest, so the noise (two seeds' squared
  // difference) falls. Measured (24², 4·10⁴ VPLs, 8 eye paths): energy
  // 1.01 at k = 1 and 4, noise 0.18 of k = 1's at k = 4.
  auto scene = MilkySphereOnAFloor();
  VplFrame f = PrepareVplFrame(*scene, {.vpls = 40000, .seed = 2});
  Image pt = test::RenderPt(*scene, {.spp = 512, .max_depth = -1, .rr_depth = 5, .seed = 2});
  double energy[2], noise[2];
  const int exits[2] = {1, 4};
  for (int i = 0; i < 2; ++i) {
    Image img[2];
    for (int seed = 0; seed < 2; ++seed) {
      VplRenderSettings r = test::CutSettings(f, 8, true);
      r.seed = uint64_t(seed + 1);
      r.subsurface_exits = exits[i];
      img[seed] = test::RenderCuts(*scene, f, r);
      ASSERT_EQ(CountNonFinite(img[seed]), 0u);
    }
    energy[i] = 0.5 * (CompareImages(img[0], pt).energy_ratio + CompareImages(img[1], pt).energy_ratio);
    noise[i] = CompareImages(img[0], img[1]).rel_mse;
    RecordProperty(fmt::format("energy_k{}", exits[i]), std::to_string(energy[i]));
    RecordProperty(fmt::format("noise_k{}", exits[i]), std::to_string(noise[i]));
  }
  EXPECT_NEAR(energy[0], 1, 0.03);
  EXPECT_NEAR(energy[1], 1, 0.03);
  EXPECT_LT(noise[1], 0.5 * noise[0]) << "four exits per entry must cut the exit's variance";
}

}  // namespace
}  // namespace bdlc
