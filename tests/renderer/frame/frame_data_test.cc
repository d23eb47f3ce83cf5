// The frame's shared data: a worker that loads it renders the pixels the
// coordinator would, bit for bit, without the VPL pass or the tree build.
#include "renderer/frame/frame_data.h"

#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/render/render_image.h"
#include "renderer/scene/loader/scene_loader.h"
#include "tests/support/temp_dir.h"

namespace bdlc {
namespace {
namespace fs = std::filesystem;

RenderSettings Settings(const std::string& method) {
  RenderSettings s;
  s.Set("method", method, "test");
  s.Set("width", "24", "test");
  s.Set("height", "20", "test");
  s.Set("spp", "4", "test");
  s.Set("vpls", "3000", "test");
  s.Set("eye_paths", "4", "test");
  s.Set("seed", "5", "test");
  s.Set("tile_size", "8", "test");
  return s;
}

Image RenderAll(const RenderFrame& f) {
  const Camera& cam = f.scene->camera();
  return RenderImage(*f.integrator, cam.width(), cam.height(), f.settings.tile_size, 0, nullptr);
}

void ExpectSamePixels(const Image& a, const Image& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  for (size_t i = 0; i < a.pixels.size(); ++i) ASSERT_EQ(a.pixels[i], b.pixels[i]) << "pixel " << i;
}

class FrameDataTest : public ::testing::TestWithParam<std::string> {};

TEST_P(FrameDataTest, AWorkerRendersTheCoordinatorsPixelsFromTheBytes) {
  fs::path cache = test::TempDir("frame_cache_" + GetParam());
  std::string xml = std::string(BDLC_SOURCE_DIR) + "/scenes/hard-lighting/spot-dark-room.xml";
  SceneBundle bundle = BundleScene(xml);
  std::unique_ptr<RenderFrame> coordinator = PrepareFrame(LoadScene(xml), Settings(GetParam()));
  Image expected = RenderAll(*coordinator);

  std::string bytes = SerializeFrameData(MakeFrameData(bundle, *coordinator));
  std::unique_ptr<RenderFrame> worker = LoadFrame(DeserializeFrameData(bytes), cache.string());
  ExpectSamePixels(RenderAll(*worker), expected);
  if (GetParam() != "pt") {
    EXPECT_EQ(worker->vpl->tree_seconds, 0) << "the worker built no tree";
    EXPECT_EQ(worker->vpl->vpls.vpls.size(), coordinator->vpl->vpls.vpls.size());
    EXPECT_EQ(worker->vpl->c_clamp, coordinator->vpl->c_clamp);
  }
  fs::remove_all(cache);
}

TEST_P(FrameDataTest, LoadingInPlaceFromTheBytesIsTheSameFrame) {
  fs::path cache = test::TempDir("frame_view_" + GetParam());
  std::string xml = std::string(BDLC_SOURCE_DIR) + "/scenes/hard-lighting/spot-dark-room.xml";
  std::unique_ptr<RenderFrame> coordinator = PrepareFrame(LoadScene(xml), Settings(GetParam()));
  std::string bytes = SerializeFrameData(MakeFrameData(BundleScene(xml), *coordinator));
  ExpectSamePixels(RenderAll(*LoadFrame(std::string_view(bytes), cache.string())), RenderAll(*coordinator));
  fs::remove_all(cache);
}

TEST_P(FrameDataTest, ATileRenderedOnAllThreadsHasTheSamePixelsAndCounters) {
  std::string xml = std::string(BDLC_SOURCE_DIR) + "/scenes/hard-lighting/spot-dark-room.xml";
  std::unique_ptr<RenderFrame> f = PrepareFrame(LoadScene(xml), Settings(GetParam()));
  Tile tile{3, 5, 4, 19, 17};  // 14 × 13: chunks of 16 pixels straddle rows
  TileResult serial = RenderTile(*f->integrator, tile), parallel = RenderTileInParallel(*f->integrator, tile);
  EXPECT_EQ(parallel.pixels, serial.pixels);
  EXPECT_EQ(parallel.counters, serial.counters);
  EXPECT_GT(serial.counters.camera_samples, 0u);
  // Per-pixel cut sizes: the same both ways, and they add up to the counters.
  EXPECT_EQ(parallel.cut_sizes, serial.cut_sizes);
  if (GetParam() == std::string("pt")) {
    EXPECT_TRUE(serial.cut_sizes.empty()) << "a method without cuts pays nothing for them";
  } else {
    ASSERT_EQ(serial.cut_sizes.size(), serial.pixels.size());
    uint64_t sum = 0;
    for (uint32_t c : serial.cut_sizes) sum += c;
    EXPECT_EQ(sum, serial.counters.cut_total);
    EXPECT_GT(*std::max_element(serial.cut_sizes.begin(), serial.cut_sizes.end()),
              *std::min_element(serial.cut_sizes.begin(), serial.cut_sizes.end()))
        << "the work differs from pixel to pixel";
  }
}

INSTANTIATE_TEST_SUITE_P(Methods, FrameDataTest, ::testing::Values("pt", "vpl"));

TEST(FrameData, TheBuiltinSceneNeedsNoBundleAndCorruptionIsRefused) {
  fs::path cache = test::TempDir("frame_cache_builtin");
  std::unique_ptr<RenderFrame> coordinator = PrepareFrame(MakeBuiltinScene(), Settings("vpl"));
  std::string bytes = SerializeFrameData(MakeFrameData(SceneBundle{}, *coordinator));
  ExpectSamePixels(RenderAll(*LoadFrame(DeserializeFrameData(bytes), cache.string())),
                   RenderAll(*coordinator));
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x01;  // inside the light data: its CRC fails
  EXPECT_THROW(LoadFrame(DeserializeFrameData(flipped), cache.string()), InputError);
  EXPECT_THROW(DeserializeFrameData(bytes.substr(0, bytes.size() - 3)), InputError);
  EXPECT_THROW(DeserializeFrameData(bytes + "?"), InputError);
  fs::remove_all(cache);
}

TEST(FrameData, EverySettingReachesTheWorker) {
  // Each key away from its default (subsurface_exits, infinite_leaf, the
  // weights' constants...) travels in the frame data: the worker's frame
  // resolves to the coordinator's settings, key for key.
  fs::path cache = test::TempDir("frame_cache_settings");
  RenderSettings s = Settings("bdlc");
  for (auto [key, value] : {std::pair<const char*, const char*>{"subsurface_exits", "7"},
                            {"infinite_leaf", "20"}, {"c_mu", "0.5"}, {"c_m", "50"}, {"cut", "vps"},
                            {"error", "0.05"}, {"max_cut", "900"}, {"vpl_importance", "off"}})
    s.Set(key, value, "test");
  std::unique_ptr<RenderFrame> coordinator = PrepareFrame(MakeBuiltinScene(), s);
  std::unique_ptr<RenderFrame> worker = LoadFrame(
      DeserializeFrameData(SerializeFrameData(MakeFrameData(SceneBundle{}, *coordinator))), cache.string());
  EXPECT_EQ(worker->settings.Pairs(), coordinator->settings.Pairs());
  EXPECT_EQ(worker->settings.subsurface_exits, 7);
  fs::remove_all(cache);
}

}  // namespace
}  // namespace bdlc
