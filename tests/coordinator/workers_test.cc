// `bdlc render --workers N`: real bdlc-worker processes over real sockets
// render the in-process image bit for bit.
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "renderer/image/image_io.h"
#include "tests/support/bdlc_process.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

struct Case {
  const char* name;
  const char* scene;  // under the source tree; "" for the built-in scene
  const char* args;
};

class Workers : public ::testing::TestWithParam<Case> {};

TEST_P(Workers, AnyNumberOfWorkersRendersTheInProcessImageBitForBit) {
  fs::path d = test::TempDir(std::string("workers_") + GetParam().name);
  nlohmann::json work0;  // the in-process render's work counts
  bool cuts = std::string(GetParam().args).find("--method pt") == std::string::npos &&
              std::string(GetParam().args).find("--method bdpt") == std::string::npos;
  auto cut_image = [&](int workers) { return (d / fmt::format("w{}.cuts.exr", workers)).string(); };
  auto render = [&](int workers) {
    std::string exr = (d / fmt::format("w{}.exr", workers)).string();
    std::string stats = (d / "stats.json").string();
    std::string scene = *GetParam().scene ? std::string(BDLC_SOURCE_DIR) + "/" + GetParam().scene : "";
    test::CommandResult r = test::Bdlc("render " + scene + " " + GetParam().args +
                                       " --log-level warn --workers " +
                                       std::to_string(workers) + " --threads 1 -o " + exr +
                                       " --stats " + stats + (cuts ? " --cuts " + cut_image(workers) : ""));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(stats);
    nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["workers"], workers);
    EXPECT_EQ(j["nonfinite_pixels"], 0);
    // The work is the same too, wherever it was done: rays, cuts, pairs.
    nlohmann::json work = {j["rays"], j["camera_samples"], j["cut_size"], j["pairs_evaluated"],
                           j["vps_per_pixel"]};
    if (workers == 0) {
      work0 = work;
    } else {
      EXPECT_EQ(work, work0) << workers << " workers";
    }
    return ReadExr(exr);
  };
  Image reference = render(0);
  for (int n : {1, 2, 3}) {
    Image img = render(n);
    ASSERT_EQ(img.pixels.size(), reference.pixels.size());
    for (size_t i = 0; i < img.pixels.size(); ++i)
      ASSERT_EQ(img.pixels[i], reference.pixels[i]) << n << " workers, pixel " << i;
    if (cuts) {  // where the solver worked, pixel by pixel, came over the wire too
      Image a = ReadExr(cut_image(0)), b = ReadExr(cut_image(n));
      EXPECT_EQ(a.pixels, b.pixels) << n << " workers";
      double sum = 0;
      for (const Color& c : a.pixels) sum += c.r;
      EXPECT_GT(sum, 0);
    }
  }
  fs::remove_all(d);
}

INSTANTIATE_TEST_SUITE_P(
    Methods, Workers,
    ::testing::Values(
        Case{"pt_builtin", "", "--method pt --spp 4 --res 40x24 --set tile_size=8"},
        Case{"bdpt_builtin", "", "--method bdpt --spp 4 --res 40x24 --set tile_size=8"},
        Case{"bdpt_scene_file", "scenes/hard-lighting/sun-window.xml",
             "--method bdpt --spp 4 --res 32x32 --set tile_size=16"},
        Case{"vpl_builtin", "", "--method vpl --vpls 5000 --eye-paths 4 --res 40x24 --set tile_size=8"},
        Case{"vpl_scene_file", "scenes/hard-lighting/spot-dark-room.xml",
             "--method vpl --vpls 5000 --eye-paths 4 --res 32x32 --set tile_size=16"},
        Case{"bdlc_builtin", "", "--method bdlc --vpls 5000 --eye-paths 4 --res 40x24 --set tile_size=8"},
        Case{"bdlc_kk_scene_file", "scenes/hard-lighting/indirect-light.xml",
             "--method bdlc-kk --vpls 5000 --eye-paths 4 --res 32x32 --set tile_size=16"},
        // Bitmaps and a mask travel in the scene bundle; the mask's hashed
        // decisions are the same in every process.
        Case{"pt_textured", "scenes/textured/room.xml", "--method pt --spp 4 --res 32x24 --set tile_size=8"},
        Case{"bdlc_textured", "scenes/textured/room.xml",
             "--method bdlc --vpls 5000 --eye-paths 4 --res 32x24 --set tile_size=8"},
        // Media: the smoke's .vol travels in the bundle; free flights and
        // tracking draw from each pixel's own numbers.
        Case{"pt_fog", "scenes/media/fog-box-g05.xml", "--method pt --spp 4 --res 32x24 --set tile_size=8"},
        Case{"pt_smoke", "scenes/media/smoke.xml", "--method pt --spp 4 --res 32x24 --set tile_size=8"},
        Case{"bdpt_fog", "scenes/media/fog-box-rgb.xml", "--method bdpt --spp 4 --res 32x24 --set tile_size=8"},
        // Medium VPLs in the shared light data; ratio tracking per pair
        // seeded by the pair's two ends.
        Case{"vpl_fog", "scenes/media/fog-box-g09.xml",
             "--method vpl --vpls 5000 --eye-paths 4 --res 32x24 --set tile_size=8"},
        Case{"bdlc_smoke", "scenes/media/smoke.xml",
             "--method bdlc --vpls 5000 --eye-paths 4 --res 32x24 --set tile_size=8"},
        // The cloth: two .vol files and the tiled, warped grid over them;
        // the spot's unclamped pairs.
        Case{"bdlc_kk_cloth", "scenes/media/cloth.xml",
             "--method bdlc-kk --vpls 2000 --eye-paths 2 --res 12x8 --set tile_size=4"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace bdlc
