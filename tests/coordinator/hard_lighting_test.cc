// The hard-lighting scenes (scenes/hard-lighting), CI-sized, through the
// `bdlc` executable: `vpl` against the project's own `pt` on lighting that
// real scenes have — a spot in a dark room, a point light by a wall, 225
// point lights, a tiny bright area light, the sun through a window, a sky —
// and bdlc, bdlc-kk and bdpt beside it.
//
// Settings: 64², 2·10^5 VPLs, 16 eye paths, the paper's 2 % and max cut,
// seeds fixed. The reference is `pt` at 1024 spp, rendered here with two
// seeds: their energies agree to ≤ 1 % on every scene (asserted; the spot's
// small patch is the noisiest, 0.7 %), so the windows below are the VPL
// estimate's own.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "renderer/image/image_io.h"
#include "renderer/image/metrics.h"
#include "tests/support/bdlc_process.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

struct Case {
  const char* scene;
  // |energy / pt − 1| allowed without clamping: the VPL estimate's noise at
  // these settings (about 3σ over seeds; see the closing note of issue 8).
  double unclamped_window;
  // The most energy the automatic clamp may remove at these settings (its
  // designed bias; at the paper's 10^6 VPLs it is about a tenth of this).
  double clamp_loss;
  // Mean cut allowed, in units of the ceiling light's at the same settings.
  double cut_ratio = 3;
};

std::string ScenePath(const char* name) {
  return std::string(BDLC_SOURCE_DIR) + "/scenes/hard-lighting/" + name + ".xml";
}

struct Outcome {  // of one render, from its stats
  double mean_luminance = 0;
  double mean_cut = 0;
  uint64_t at_max_cut = 0;
  uint64_t nonfinite = 0;
};

Outcome Render(const std::string& scene, const std::string& args, const fs::path& dir) {
  std::string exr = (dir / "out.exr").string(), stats = (dir / "stats.json").string();
  test::CommandResult r = test::Bdlc("render " + scene + " --res 64x64 --log-level warn " + args +
                                     " -o " + exr + " --stats " + stats);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(stats);
  nlohmann::json j = nlohmann::json::parse(in);
  return {j["mean_luminance"].get<double>(), j["cut_size"]["mean"].get<double>(),
          j["cut_size"]["at_max_cut"].get<uint64_t>(), j["nonfinite_pixels"].get<uint64_t>()};
}

constexpr const char* kVplSettings = "--vpls 200000 --eye-paths 16 --seed 3";
const std::string kVpl = std::string("--method vpl ") + kVplSettings;

class HardLighting : public ::testing::TestWithParam<Case> {};

TEST_P(HardLighting, VplMatchesPathTracingUpToTheClampWithBoundedCuts) {
  fs::path dir = test::TempDir(std::string("hard_lighting_") + GetParam().scene);
  std::string scene = ScenePath(GetParam().scene);
  Outcome pt1 = Render(scene, "--method pt --spp 1024 --seed 1", dir);
  Outcome pt2 = Render(scene, "--method pt --spp 1024 --seed 2", dir);
  ASSERT_GT(pt1.mean_luminance, 0);
  ASSERT_NEAR(pt1.mean_luminance / pt2.mean_luminance, 1, 0.01) << "the reference is too noisy";
  double reference = 0.5 * (pt1.mean_luminance + pt2.mean_luminance);

  // Without the clamp VPL rendering is unbiased: each kind of light's VPLs
  // (on the light, at infinity, merged or not) must carry its whole light.
  Outcome off = Render(scene, kVpl + " --set clamp=off", dir);
  EXPECT_NEAR(off.mean_luminance / reference, 1, GetParam().unclamped_window);
  EXPECT_EQ(off.nonfinite, 0u);

  // The automatic clamp removes some light near the VPLs, never adds any.
  Outcome clamped = Render(scene, kVpl, dir);
  double ratio = clamped.mean_luminance / reference;
  EXPECT_GE(ratio, 1 - GetParam().clamp_loss);
  EXPECT_LE(ratio, off.mean_luminance / reference + 1e-3);
  EXPECT_EQ(clamped.nonfinite, 0u);

  // Work is bounded: within 3× (by default) the cut of the room with its
  // usual ceiling light at the same settings, and no pixel stopped by max_cut.
  Outcome baseline = Render(ScenePath("ceiling-light"), kVpl, dir);
  EXPECT_LE(clamped.mean_cut, GetParam().cut_ratio * baseline.mean_cut);
  EXPECT_EQ(clamped.at_max_cut, 0u);

  // bdlc and bdlc-kk under the same light, clamped: finite, they lose at
  // most what vpl's clamp may, add no more than vpl's noise window, and cut
  // within twice vpl's mean (recorded beside it). Measured, energy and mean
  // cut (vpl; bdlc; bdlc-kk): ceiling 0.988, 437; 0.995, 529; 0.996, 666.
  // Spot 0.994, 450; 0.994, 454; 0.994, 647. Point by a wall 0.980, 466;
  // 1.000, 584; 0.999, 741. 225 points 0.972, 604; 0.981, 669; 0.983, 839.
  // Tiny area 0.993, 523; 1.004, 593; 1.006, 797. Sun 1.001, 481; 1.003,
  // 500; 1.003, 670. Sky 0.992, 407; 1.003, 547; 1.003, 653.
  RecordProperty("vpl_energy", std::to_string(ratio));
  RecordProperty("vpl_mean_cut", std::to_string(clamped.mean_cut));
  for (const char* method : {"bdlc", "bdlc-kk"}) {
    Outcome b = Render(scene, std::string("--method ") + method + " " + kVplSettings, dir);
    double r = b.mean_luminance / reference;
    RecordProperty(std::string(method) + "_energy", std::to_string(r));
    RecordProperty(std::string(method) + "_mean_cut", std::to_string(b.mean_cut));
    EXPECT_EQ(b.nonfinite, 0u) << method;
    EXPECT_GE(r, 1 - GetParam().clamp_loss) << method;
    EXPECT_LE(r, 1 + GetParam().unclamped_window) << method;
    EXPECT_LE(b.mean_cut, 2 * clamped.mean_cut) << method;
  }

  // bdpt is unbiased: within vpl's unclamped window of the reference
  // (its noise at 256 spp is below the VPL estimate's at these settings).
  // Measured: ceiling 1.001, spot 1.002, point by a wall 0.998, 225 points
  // 0.997, tiny area 1.000, sun 1.001, sky 1.000.
  Outcome bdpt = Render(scene, "--method bdpt --spp 256 --seed 4", dir);
  RecordProperty("bdpt_energy", std::to_string(bdpt.mean_luminance / reference));
  EXPECT_EQ(bdpt.nonfinite, 0u);
  EXPECT_NEAR(bdpt.mean_luminance / reference, 1, GetParam().unclamped_window);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Scenes, HardLighting,
                         ::testing::Values(Case{"ceiling-light", 0.02, 0.03},
                                           Case{"spot-dark-room", 0.08, 0.03},
                                           Case{"point-near-wall", 0.03, 0.08},
                                           Case{"many-points", 0.02, 0.12},
                                           Case{"tiny-area", 0.02, 0.04},
                                           Case{"sun-window", 0.04, 0.06},
                                           Case{"env-only", 0.02, 0.04}),
                         [](const auto& info) {
                           std::string n = info.param.scene;
                           for (char& c : n) if (c == '-') c = '_';
                           return n;
                         });

TEST(BitmapEnvironmentLight, VplWithoutTheClampAndBdptMatchPathTracing) {
  // The one light whose VPLs the room set does not make: an importance-
  // sampled lat-long map (a sky gradient and a small, 200× brighter sun),
  // over a floor and a sphere. Without the clamp, vpl is unbiased; so is bdpt.
  fs::path dir = test::TempDir("envmap_vpl");
  Image sky;
  sky.width = 64;
  sky.height = 32;
  sky.pixels.resize(64 * 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x) {
      float up = 1 - (y + 0.5f) / 16;  // 1 at the zenith row, < 0 below the horizon
      sky.pixels[y * 64 + x] = Color(0.2f, 0.3f, 0.5f) * std::max(0.05f, up);
      if (std::abs(x - 20) <= 1 && std::abs(y - 8) <= 1) sky.pixels[y * 64 + x] = Color(100, 90, 70);
    }
  WriteExr((dir / "sky.exr").string(), sky);
  std::ofstream(dir / "scene.xml") << R"(<scene version="3.0.0">
    <sensor type="perspective"><float name="fov" value="50"/>
      <transform name="to_world"><lookat origin="0, 2, 6" target="0, 0.5, 0" up="0, 1, 0"/></transform>
      <film type="hdrfilm"><integer name="width" value="48"/><integer name="height" value="48"/></film>
    </sensor>
    <emitter type="envmap"><string name="filename" value="sky.exr"/></emitter>
    <shape type="rectangle"><transform name="to_world"><scale value="5"/><rotate x="1" angle="-90"/></transform>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="0" y="1" z="0"/><float name="radius" value="1"/>
      <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.5, 0.3"/></bsdf></shape>
  </scene>)";
  std::string scene = (dir / "scene.xml").string();
  auto render = [&](const std::string& args) {
    std::string exr = (dir / "out.exr").string(), stats = (dir / "stats.json").string();
    test::CommandResult r =
        test::Bdlc("render " + scene + " --log-level warn " + args + " -o " + exr + " --stats " + stats);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(stats);
    return nlohmann::json::parse(in)["mean_luminance"].get<double>();
  };
  double pt1 = render("--method pt --spp 512 --seed 1"), pt2 = render("--method pt --spp 512 --seed 2");
  ASSERT_NEAR(pt1 / pt2, 1, 0.01);
  double vpl = render("--method vpl --vpls 100000 --eye-paths 16 --seed 3 --set clamp=off");
  EXPECT_NEAR(vpl / (0.5 * (pt1 + pt2)), 1, 0.02);
  double bdpt = render("--method bdpt --spp 256 --seed 4");
  EXPECT_NEAR(bdpt / (0.5 * (pt1 + pt2)), 1, 0.02);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace bdlc
