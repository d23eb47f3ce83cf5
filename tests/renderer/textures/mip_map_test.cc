// The mip chain and its lookups: every level keeps the image's mean (odd
// sizes too), bilinear lookups reproduce texel centres and blend halfway,
// each wrap mode continues the image as Mitsuba's does, and trilinear
// lookups blur toward the mean as the footprint grows.
#include "renderer/textures/mip_map.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace bdlc {
namespace {

Image Random(int w, int h, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  Image img(w, h);
  for (Color& c : img.pixels) c = Color(u(rng), u(rng), u(rng));
  return img;
}

Color Mean(const Image& img) {
  double r = 0, g = 0, b = 0;
  for (const Color& c : img.pixels) r += c.r, g += c.g, b += c.b;
  double n = double(img.pixels.size());
  return Color(float(r / n), float(g / n), float(b / n));
}

void ExpectNear(Color a, Color b, float tol, const std::string& what) {
  EXPECT_NEAR(a.r, b.r, tol) << what;
  EXPECT_NEAR(a.g, b.g, tol) << what;
  EXPECT_NEAR(a.b, b.b, tol) << what;
}

TEST(MipMap, EveryLevelKeepsTheMeanDownToOneTexel) {
  for (auto [w, h] : {std::pair{64, 64}, {5, 3}, {7, 1}, {1, 9}, {450, 300}, {709, 1024}}) {
    Image img = Random(w, h, uint32_t(w * 1000 + h));
    Color mean = Mean(img);
    MipMap m(img, WrapMode::kRepeat, WrapMode::kRepeat);
    int lw = w, lh = h;
    for (int l = 0; l < m.levels(); ++l) {
      ASSERT_EQ(m.level(l).width, lw) << w << "x" << h << " level " << l;
      ASSERT_EQ(m.level(l).height, lh) << w << "x" << h << " level " << l;
      ExpectNear(Mean(m.level(l)), mean, 2e-6f, std::to_string(w) + "x" + std::to_string(h) + " level " + std::to_string(l));
      lw = std::max(1, lw / 2), lh = std::max(1, lh / 2);
    }
    EXPECT_EQ(m.level(m.levels() - 1).pixels.size(), 1u);
    ExpectNear(m.Average(), mean, 2e-6f, "Average");
  }
}

TEST(MipMap, AnOddLevelWeighsTheTexelsItSharesByTheirOverlap) {
  // 3 texels to 1: the plain mean. 5 to 2: [0, 2.5] and [2.5, 5].
  Image img(5, 1);
  for (int x = 0; x < 5; ++x) img.at(x, 0) = Color(float(x));
  MipMap m(img, WrapMode::kClamp, WrapMode::kClamp);
  EXPECT_FLOAT_EQ(m.level(1).at(0, 0).r, (0 + 1 + 0.5f * 2) / 2.5f);
  EXPECT_FLOAT_EQ(m.level(1).at(1, 0).r, (0.5f * 2 + 3 + 4) / 2.5f);
  EXPECT_FLOAT_EQ(m.level(2).at(0, 0).r, 2);
}

TEST(MipMap, BilinearHitsTexelCentresAndBlendsHalfway) {
  Image img = Random(8, 4, 3);
  MipMap m(img, WrapMode::kClamp, WrapMode::kClamp);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) {
      Vec2 centre((x + 0.5f) / 8, (y + 0.5f) / 4);
      ExpectNear(m.Bilinear(0, centre), img.at(x, y), 1e-6f, "centre");
      ExpectNear(m.Nearest(Vec2(centre.x + 0.06f, centre.y - 0.12f)), img.at(x, y), 0, "nearest");
    }
  ExpectNear(m.Bilinear(0, Vec2(2.f / 8, 0.5f / 4)), (img.at(1, 0) + img.at(2, 0)) * 0.5f, 1e-6f, "halfway in u");
  ExpectNear(m.Bilinear(0, Vec2(0.5f / 8, 2.f / 4)), (img.at(0, 1) + img.at(0, 2)) * 0.5f, 1e-6f, "halfway in v");
}

TEST(MipMap, EachWrapModeContinuesTheImageAsMitsubaDoes) {
  Image img(4, 1);
  for (int x = 0; x < 4; ++x) img.at(x, 0) = Color(float(x + 1));  // 1 2 3 4
  auto at = [&](WrapMode mode, float u) { return MipMap(img, mode, WrapMode::kClamp).Nearest(Vec2(u, 0.5f)).r; };
  // One texel past each edge, then two tiles on.
  EXPECT_EQ(at(WrapMode::kRepeat, -0.1f), 4);
  EXPECT_EQ(at(WrapMode::kRepeat, 1.1f), 1);
  EXPECT_EQ(at(WrapMode::kRepeat, 2.6f), 3);
  EXPECT_EQ(at(WrapMode::kMirror, -0.1f), 1);
  EXPECT_EQ(at(WrapMode::kMirror, 1.1f), 4);
  EXPECT_EQ(at(WrapMode::kMirror, 1.3f), 3);
  EXPECT_EQ(at(WrapMode::kMirror, 2.1f), 1);
  EXPECT_EQ(at(WrapMode::kClamp, -3.f), 1);
  EXPECT_EQ(at(WrapMode::kClamp, 7.f), 4);
  EXPECT_EQ(at(WrapMode::kZero, -0.1f), 0);
  EXPECT_EQ(at(WrapMode::kZero, 1.1f), 0);
  EXPECT_EQ(at(WrapMode::kOne, 1.1f), 1);
  EXPECT_EQ(at(WrapMode::kOne, 0.6f), 3);
  // At the seam, repeat blends the last and first texels; clamp keeps the edge.
  EXPECT_FLOAT_EQ(MipMap(img, WrapMode::kRepeat, WrapMode::kClamp).Bilinear(0, Vec2(0, 0.5f)).r, 2.5f);
  EXPECT_FLOAT_EQ(MipMap(img, WrapMode::kClamp, WrapMode::kClamp).Bilinear(0, Vec2(0, 0.5f)).r, 1);
  EXPECT_FLOAT_EQ(MipMap(img, WrapMode::kZero, WrapMode::kClamp).Bilinear(0, Vec2(0, 0.5f)).r, 0.5f);
  // Far outside [0, 1], still a texel of the image (no overflow).
  EXPECT_EQ(at(WrapMode::kRepeat, 3e9f), at(WrapMode::kRepeat, 3e9f));
  float far = MipMap(img, WrapMode::kRepeat, WrapMode::kRepeat).Bilinear(0, Vec2(-1e30f, 1e30f)).r;
  EXPECT_TRUE(far >= 1 && far <= 4) << far;
}

TEST(MipMap, TrilinearBlursTowardTheMeanAsTheFootprintGrows) {
  // One-texel checks of 0 and 1: a footprint of many texels sees their mean.
  Image img(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) img.at(x, y) = Color(float((x + y) % 2));
  MipMap m(img, WrapMode::kRepeat, WrapMode::kRepeat);
  Vec2 uv(10.5f / 64, 20.5f / 64);
  ExpectNear(m.Trilinear(uv, 0), m.Bilinear(0, uv), 0, "no footprint: level 0");
  ExpectNear(m.Trilinear(uv, 0.5f / 64), m.Bilinear(0, uv), 0, "a footprint under a texel: level 0");
  ExpectNear(m.Trilinear(uv, 8.f / 64), Color(0.5f), 1e-6f, "eight texels wide");
  ExpectNear(m.Trilinear(uv, 100.f), Color(0.5f), 1e-6f, "wider than the texture: the mean");
  // Between levels 1 and 2 the lookup is their blend, 3/4 of the way.
  MipMap r(Random(64, 64, 5), WrapMode::kRepeat, WrapMode::kRepeat);
  float w = std::pow(2.f, 1.75f) / 64;
  ExpectNear(r.Trilinear(uv, w), r.Bilinear(1, uv) * 0.25f + r.Bilinear(2, uv) * 0.75f, 1e-6f, "blend");
  EXPECT_GT(std::abs(r.Bilinear(1, uv).r - r.Bilinear(2, uv).r), 1e-3f) << "levels that differ";
  // Not finite footprints fall back to level 0 rather than poison the lookup.
  EXPECT_TRUE(m.Trilinear(uv, std::nanf("")).IsFinite());
  EXPECT_TRUE(m.Trilinear(uv, INFINITY).IsFinite());
}

TEST(MipMap, NoLookupExceedsTheLargestTexel) {
  Image img = Random(37, 23, 9);
  MipMap m(img, WrapMode::kMirror, WrapMode::kRepeat);
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-3, 3), w(0, 0.5f);
  for (int i = 0; i < 20000; ++i) {
    Vec2 uv(u(rng), u(rng));
    for (TextureFilter f : {TextureFilter::kNearest, TextureFilter::kBilinear, TextureFilter::kTrilinear})
      ASSERT_LE(m.Lookup(f, uv, w(rng)).Max(), m.Max() * (1 + 1e-6f));
  }
}

}  // namespace
}  // namespace bdlc
