// The adaptation luminance L_a on synthetic images whose mid-grey is known.
#include "renderer/image/adaptation.h"

#include <cmath>

#include <gtest/gtest.h>

namespace bdlc {
namespace {

constexpr int kN = 64;

std::vector<float> Uniform(float v) { return std::vector<float>(kN * kN, v); }

// A square patch of `v`, `size` pixels wide, at (x0, y0).
void Patch(std::vector<float>* img, int x0, int y0, int size, float v) {
  for (int y = y0; y < y0 + size; ++y)
    for (int x = x0; x < x0 + size; ++x) (*img)[y * kN + x] = v;
}

// The plain log-average (Reinhard et al. 2002) with a small offset for
// black pixels: what L_a was before, and what the dark scenes defeat.
float PlainLogAverage(const std::vector<float>& img) {
  double sum = 0;
  for (float v : img) sum += std::log(1e-6 + v);
  return float(std::exp(sum / img.size()));
}

TEST(AdaptationLuminance, UniformGreyIsItself) {
  EXPECT_NEAR(AdaptationLuminance(Uniform(0.18f), kN, kN), 0.18f, 1e-6f);
  EXPECT_NEAR(AdaptationLuminance(Uniform(3e4f), kN, kN), 3e4f, 3e4f * 1e-6f);
}

TEST(AdaptationLuminance, MostlyBlackWithALitPatchIsThePatch) {
  // 3.5 % of the image lit, the rest exactly black: the patch's own value.
  std::vector<float> img = Uniform(0);
  Patch(&img, 20, 30, 12, 0.5f);
  EXPECT_NEAR(AdaptationLuminance(img, kN, kN), 0.5f, 1e-6f);
}

TEST(AdaptationLuminance, DarkRoomLitByASpotAdaptsToThePatch) {
  // A patch 500× brighter than the rest, which it lights: within a factor
  // 2 of the patch (the plain log-average is 300× below it).
  std::vector<float> img = Uniform(1e-3f);
  Patch(&img, 20, 30, 12, 0.5f);
  float la = AdaptationLuminance(img, kN, kN);
  EXPECT_GT(la, 0.25f);
  EXPECT_LE(la, 0.5f);
  EXPECT_LT(PlainLogAverage(img), 2e-3f);  // the failure this replaces
}

TEST(AdaptationLuminance, IsolatedHotPixelsDoNotMoveIt) {
  // Twenty isolated pixels at 10^5 × the image (0.5 % of it) would hold
  // 91 % of the light; the median filter removes them.
  std::vector<float> img = Uniform(0.18f);
  for (int k = 0; k < 20; ++k) img[(3 * k + 1) * kN + (7 * k + 5) % kN] = 1.8e4f;
  EXPECT_NEAR(AdaptationLuminance(img, kN, kN), 0.18f, 1e-6f);
}

TEST(AdaptationLuminance, ATwoToneImageLiesBetweenItsTones) {
  // Half at 0.05, half at 0.2: the light-weighted log-average, exp((0.05 ln
  // 0.05 + 0.2 ln 0.2) / 0.25) = 0.152, above the plain one (0.1).
  std::vector<float> img = Uniform(0.05f);
  for (int y = 0; y < kN; ++y)
    for (int x = kN / 2; x < kN; ++x) img[y * kN + x] = 0.2f;
  EXPECT_NEAR(AdaptationLuminance(img, kN, kN), 0.1516f, 1e-3f);
}

TEST(AdaptationLuminance, NothingLitGivesZeroAndNonFiniteCountsAsUnlit) {
  EXPECT_EQ(AdaptationLuminance(Uniform(0), kN, kN), 0.f);
  std::vector<float> img = Uniform(0.3f);
  img[5] = NAN;
  img[900] = INFINITY;
  img[2000] = -1;
  EXPECT_NEAR(AdaptationLuminance(img, kN, kN), 0.3f, 1e-6f);
  EXPECT_EQ(AdaptationLuminance({}, 0, 0), 0.f);
}

}  // namespace
}  // namespace bdlc
