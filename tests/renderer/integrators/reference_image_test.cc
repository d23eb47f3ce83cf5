// The path tracer against an independent renderer: Mitsuba 0.6's render of
// its Cornell box (../shared/scenes/cbox-mitsuba06/cbox.exr, 127 spp).
//
// The scene gives the emitter as a spectrum. Mitsuba's renders turn that
// spectrum into RGB (36.774, 21.975, 5.507) — the value mitsuba-data's
// cbox-rgb.xml publishes for half this spectrum, doubled — while bdlc's
// CIE 1931 integration gives (41.3, 21.8, 5.5): conventions for emitter
// spectra differ, transport should not. So the comparison uses the
// published RGB for the emitter and bdlc's own conversion for every
// reflectance.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "renderer/image/image_io.h"
#include "renderer/image/metrics.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

Image Downsample(const Image& img, int f) {
  Image out(img.width / f, img.height / f);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      Color sum;
      for (int j = 0; j < f; ++j)
        for (int i = 0; i < f; ++i) sum += img.at(x * f + i, y * f + j);
      out.at(x, y) = sum / float(f * f);
    }
  return out;
}

TEST(ReferenceImage, CornellBoxMatchesMitsuba06InEnergyPerChannel) {
  std::string dir = test::SharedScenes();
  if (dir.empty()) GTEST_SKIP() << "../shared/scenes is absent: no reference image to compare";
  std::string scene_dir = dir + "/cbox-mitsuba06";
  std::ifstream in(scene_dir + "/cbox.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  const std::string spectrum =
      R"(<spectrum name="radiance" value="400:0, 500:16, 600:31.2, 700:36.8"/>)";
  size_t pos = xml.find(spectrum);
  ASSERT_NE(pos, std::string::npos) << "cbox.xml changed: emitter spectrum not found";
  xml.replace(pos, spectrum.size(), R"(<rgb name="radiance" value="36.774, 21.9746, 5.50714"/>)");

  auto scene = LoadSceneFromString(xml, "cbox.xml", scene_dir);
  // A 128² image with a box filter over 4×4 reference pixels: each pixel has
  // the expectation of the mean of those 16 pixels.
  CameraParams cp = scene->camera().params();
  cp.width = cp.height = 128;
  scene->SetCamera(cp);
  scene->Finalize();
  Image ours = test::RenderPt(*scene, {.spp = 1024, .max_depth = scene->hints().max_depth,
                                       .rr_depth = scene->hints().rr_depth, .seed = 1});
  Image ref = Downsample(ReadImage(scene_dir + "/cbox.exr"), 4);
  ASSERT_EQ(CountNonFinite(ours), 0u);

  // Per channel: mean ratio, with the noise of the difference of the means
  // estimated from the per-pixel differences (pixels are independent).
  for (int c = 0; c < 3; ++c) {
    double so = 0, sr = 0, sd = 0, sd2 = 0;
    for (size_t i = 0; i < ours.pixels.size(); ++i) {
      double d = double(ours.pixels[i][c]) - ref.pixels[i][c];
      so += ours.pixels[i][c];
      sr += ref.pixels[i][c];
      sd += d;
      sd2 += d * d;
    }
    double n = double(ours.pixels.size());
    double mean_d = sd / n, se = std::sqrt((sd2 / n - mean_d * mean_d) / n);
    double ratio = so / sr, ratio_noise = se / (sr / n);
    RecordProperty("channel_" + std::to_string(c) + "_ratio", std::to_string(ratio));
    RecordProperty("channel_" + std::to_string(c) + "_noise", std::to_string(ratio_noise));
    // Measured 0.9961, 0.9988, 0.9972: within 1 % per channel, or 5σ of
    // the noise where that is more.
    EXPECT_NEAR(ratio, 1.0, std::max(5 * ratio_noise, 0.01))
        << "channel " << c << ": ratio " << ratio << " ± " << ratio_noise;
  }
  ImageMetrics m = CompareImages(ours, ref);
  // Measured 0.998: the README's "to 0.2 %", asserted with some room.
  RecordProperty("energy_ratio", std::to_string(m.energy_ratio));
  EXPECT_NEAR(m.energy_ratio, 1.0, 0.005);
  // Structure: measured 0.0085 (mostly the reference's own noise); the
  // triangle-sampling bug of the first version, which kept the energy but
  // moved the light, measured 0.022.
  EXPECT_LT(m.rel_mse, 0.012);
}

}  // namespace
}  // namespace bdlc
