#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <stb_image.h>

#include "renderer/core/error.h"
#include "renderer/core/rng.h"
#include "renderer/image/false_color.h"
#include "renderer/image/image_io.h"
#include "renderer/image/metrics.h"

namespace bdlc {
namespace {

std::string Temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("bdlc_image_test_" + name)).string();
}

TEST(Exr, RoundTripsFloatPixelsAndMetadata) {
  Image img(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x) img.at(x, y) = Color(x * 0.1f, y * 1e-5f, 1e4f + x);
  std::string path = Temp("rt.exr");
  WriteExr(path, img, {{"method", "pt"}, {"seed", "42"}});
  ImageMetadata md;
  Image back = ReadExr(path, &md);
  ASSERT_EQ(back.width, 7);
  ASSERT_EQ(back.height, 5);
  for (size_t i = 0; i < img.pixels.size(); ++i) EXPECT_EQ(back.pixels[i], img.pixels[i]);
  EXPECT_EQ(md["method"], "pt");
  EXPECT_EQ(md["seed"], "42");
  EXPECT_FALSE(std::filesystem::exists(path + ".part"));
  std::remove(path.c_str());
}

TEST(Exr, ReadingGarbageIsAClearError) {
  std::string path = Temp("garbage.exr");
  FILE* f = std::fopen(path.c_str(), "wb");
  std::fputs("not an image", f);
  std::fclose(f);
  try {
    ReadImage(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
  std::remove(path.c_str());
  EXPECT_THROW(ReadImage(Temp("missing.exr")), InputError);
  EXPECT_THROW(ReadImage(Temp("x.tiff")), InputError);
}

TEST(Png, WritesWhatItDecodesToAndMasksNothingButNonFinite) {
  // Decoded again (stb_image): the sRGB encoding of each linear value,
  // clamped to [0, 1]; only the non-finite channel becomes 0.
  Image img(4, 3);
  img.at(0, 0) = Color(0.5f, 0.f, 1.f);
  img.at(1, 1) = Color(NAN, 1, 0.2f);
  img.at(3, 2) = Color(4.f, 0.0031308f, INFINITY);
  std::string path = Temp("p.png");
  WritePng(path, img);
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load(path.c_str(), &w, &h, &n, 3);
  ASSERT_NE(px, nullptr);
  EXPECT_EQ(w, 4);
  EXPECT_EQ(h, 3);
  auto at = [&](int x, int y, int c) { return int(px[3 * (y * w + x) + c]); };
  EXPECT_EQ(at(0, 0, 0), 188);  // 255 · (1.055 · 0.5^(1/2.4) − 0.055) = 187.5
  EXPECT_EQ(at(0, 0, 1), 0);
  EXPECT_EQ(at(0, 0, 2), 255);
  EXPECT_EQ(at(1, 1, 0), 0);    // NaN
  EXPECT_EQ(at(1, 1, 1), 255);
  EXPECT_EQ(at(1, 1, 2), 124);  // 255 · (1.055 · 0.2^(1/2.4) − 0.055) = 124.3
  EXPECT_EQ(at(3, 2, 0), 255);  // clamped
  EXPECT_EQ(at(3, 2, 1), 10);   // the linear segment's end: 12.92 · 0.0031308 · 255
  EXPECT_EQ(at(3, 2, 2), 0);    // +∞
  EXPECT_EQ(at(2, 0, 0), 0);
  stbi_image_free(px);
  std::remove(path.c_str());
}

TEST(Png, EncodedInMemoryDecodesToTheToneMappedBytes) {
  Image img(5, 2);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = Color(0.1f * float(i), 0.5f, 2.f);
  std::vector<uint8_t> rgb = ToneMap(img, -1);  // one stop down: 2 → 1, still white
  EXPECT_EQ(rgb[2], 255);
  std::string png = EncodePng(5, 2, rgb);
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(png.data()), int(png.size()),
                                            &w, &h, &n, 3);
  ASSERT_NE(px, nullptr);
  ASSERT_EQ(w * h, 10);
  EXPECT_EQ(std::vector<uint8_t>(px, px + 30), rgb);
  stbi_image_free(px);
  EXPECT_THROW(EncodePng(5, 3, rgb), std::runtime_error) << "bytes for another size";
}

TEST(FalseColorMap, RunsDarkToBrightAndClampsOnLinearAndLogScales) {
  auto luma = [](Rgb8 c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; };
  double last = -1;
  for (int i = 0; i <= 64; ++i) {  // perceptually ordered: brightness rises throughout
    double l = luma(Viridis(i / 64.0));
    EXPECT_GT(l, last) << i;
    last = l;
  }
  EXPECT_EQ(Viridis(-3), Viridis(0));
  EXPECT_EQ(Viridis(7), Viridis(1));
  EXPECT_EQ(Viridis(NAN), Viridis(0));
  std::vector<uint8_t> lin = FalseColor({0, 5, 10, 20}, 0, 10, false);
  ASSERT_EQ(lin.size(), 12u);
  EXPECT_EQ(Rgb8({lin[3], lin[4], lin[5]}), Viridis(0.5));
  EXPECT_EQ(Rgb8({lin[9], lin[10], lin[11]}), Viridis(1));
  std::vector<uint8_t> lg = FalseColor({1e-3, 1e-2, 1, 0}, 1e-3, 1, true);
  EXPECT_EQ(Rgb8({lg[0], lg[1], lg[2]}), Viridis(0));
  EXPECT_EQ(Rgb8({lg[3], lg[4], lg[5]}), Viridis(1.0 / 3));  // a third of the decades
  EXPECT_EQ(Rgb8({lg[6], lg[7], lg[8]}), Viridis(1));
  EXPECT_EQ(Rgb8({lg[9], lg[10], lg[11]}), Viridis(0)) << "zero on a log scale: the low end";
}

TEST(Metrics, KnownValues) {
  Image ref(2, 1), img(2, 1);
  ref.at(0, 0) = Color(1.f);
  ref.at(1, 0) = Color(0.f);
  img.at(0, 0) = Color(1.1f);
  img.at(1, 0) = Color(0.1f);
  ImageMetrics m = CompareImages(img, ref);
  // relMSE: ((0.01/1.01) + (0.01/0.01)) / 2
  EXPECT_NEAR(m.rel_mse, (0.01 / 1.01 + 1.0) / 2, 1e-6);
  EXPECT_NEAR(m.rmse, 0.1, 1e-6);
  EXPECT_NEAR(m.max_abs_error, 0.1, 1e-6);
  EXPECT_NEAR(m.energy_ratio, 1.2, 1e-5);
  EXPECT_EQ(m.nonfinite_pixels, 0u);
}

TEST(Metrics, TrimmedRelMseLeavesOutTheThousandthOfWorstPixels) {
  // 2000 pixels of reference 1: 1997 off by 0.1, one by 0.2, and two
  // fireflies of 100. Trimming drops the two largest (2000 / 1000).
  Image ref(2000, 1), img(2000, 1);
  for (int x = 0; x < 2000; ++x) ref.at(x, 0) = Color(1.f), img.at(x, 0) = Color(1.1f);
  img.at(7, 0) = Color(1.2f);
  img.at(500, 0) = img.at(1500, 0) = Color(101.f);
  ImageMetrics m = CompareImages(img, ref);
  double small = 0.01 / 1.01, mid = 0.04 / 1.01, firefly = 1e4 / 1.01;
  EXPECT_NEAR(m.rel_mse, (1997 * small + mid + 2 * firefly) / 2000, 1e-6 * m.rel_mse);
  EXPECT_NEAR(m.rel_mse_trimmed, (1997 * small + mid) / 1998, 1e-5 * small);
  // Fewer than 1000 pixels: nothing is left out.
  Image ones(10, 1), spot(10, 1);
  for (int x = 0; x < 10; ++x) ones.at(x, 0) = spot.at(x, 0) = Color(1.f);
  spot.at(3, 0) = Color(101.f);
  ImageMetrics few = CompareImages(spot, ones);
  EXPECT_GT(few.rel_mse, 100);
  EXPECT_EQ(few.rel_mse_trimmed, few.rel_mse);
}

TEST(Metrics, CountsNonFiniteAndRefusesSizeMismatch) {
  Image a(2, 2), b(2, 2), c(3, 2);
  a.at(0, 0) = Color(INFINITY, 0, 0);
  a.at(1, 1) = Color(NAN);
  ImageMetrics m = CompareImages(a, b);
  EXPECT_EQ(m.nonfinite_pixels, 2u);
  EXPECT_TRUE(std::isfinite(m.rel_mse));
  EXPECT_THROW(CompareImages(a, c), InputError);
}

TEST(Metrics, SplitsBiasFromNoiseOverRuns) {
  // Synthetic runs: reference 2 (r² + ε = 4.01), each run 2 + b + N(0, σ²)
  // per pixel and channel, b = 0.1, σ = 0.3, over 128² pixels. Then bias² =
  // b² / 4.01, noise = σ² / 4.01, one run's relMSE about their sum, and
  // the mean image's bias² + noise / K; without bias, bias² ≈ 0.
  Image ref(128, 128);
  for (Color& c : ref.pixels) c = Color(2.f);
  Sampler rng(1, 2, 3, 4);
  auto gauss = [&] {  // Box–Muller
    float u1 = std::max(rng.Next1D(), 1e-7f), u2 = rng.Next1D();
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * kPi * u2);
  };
  for (float b : {0.1f, 0.f}) {
    std::vector<Image> runs(4, Image(128, 128));
    for (Image& run : runs)
      for (Color& c : run.pixels) c = Color(2 + b + 0.3f * gauss(), 2 + b + 0.3f * gauss(), 2 + b + 0.3f * gauss());
    BiasNoise s = SplitBiasNoise(runs, ref);
    double noise = 0.09 / 4.01, bias2 = b * b / 4.01;
    EXPECT_EQ(s.runs, 4);
    EXPECT_NEAR(s.noise, noise, 0.03 * noise) << b;
    EXPECT_NEAR(s.bias2, bias2, 0.05 * noise) << b;
    EXPECT_NEAR(s.mean_rel_mse, bias2 + noise, 0.03 * noise) << b;
    EXPECT_NEAR(s.rel_mse_of_mean, bias2 + noise / 4, 0.03 * noise) << b;
  }
  EXPECT_THROW(SplitBiasNoise({ref}, ref), InputError);
  EXPECT_THROW(SplitBiasNoise({ref, Image(2, 2)}, ref), InputError);
}

}  // namespace
}  // namespace bdlc
