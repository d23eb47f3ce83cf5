#include <cmath>

#include <gtest/gtest.h>

#include "renderer/core/rng.h"
#include "renderer/sampling/distribution.h"
#include "renderer/sampling/warp.h"
#include "tests/support/chi_square.h"

namespace bdlc {
namespace {

TEST(SquareToTriangle, StaysInsideAndIsUniform) {
  // Bin the triangle (b1, b2) into a grid of equal-area cells: the unit
  // square split into 32×32 cells, the lower-left half of it.
  constexpr int kN = 32, kSamples = 1 << 20;
  std::vector<double> count(kN * kN, 0);
  Sampler s(1, 2, 3, 4);
  for (int i = 0; i < kSamples; ++i) {
    Vec2 b = SquareToTriangle(s.Next2D());
    ASSERT_GE(b.x, 0);
    ASSERT_GE(b.y, 0);
    ASSERT_LE(b.x + b.y, 1 + 1e-6f);
    count[std::min(int(b.x * kN), kN - 1) * kN + std::min(int(b.y * kN), kN - 1)] += 1;
  }
  // Full cells below the diagonal have area 1/kN², diagonal ones half of it.
  double chi2 = 0;
  int cells = 0;
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < kN; ++j) {
      double area = i + j < kN - 1 ? 1.0 : (i + j == kN - 1 ? 0.5 : 0.0);
      double e = kSamples * area / (kN * kN) * 2;
      if (e == 0) {
        EXPECT_EQ(count[i * kN + j], 0);
        continue;
      }
      chi2 += (count[i * kN + j] - e) * (count[i * kN + j] - e) / e;
      ++cells;
    }
  EXPECT_GT(test::ChiSquarePValue(chi2, cells - 1), 1e-3) << "chi2 " << chi2;
}

TEST(SquareToCosineHemisphere, MatchesItsPdf) {
  Sampler s(5, 6, 7, 8);
  test::ChiSquareConfig c;
  c.scale = 3;
  auto r = test::ChiSquareTest(
      c, [&](int, Vec3* w) { *w = SquareToCosineHemisphere(s.Next2D()); return true; },
      [](const Vec3& w) { return double(CosineHemispherePdf(w)); });
  EXPECT_GT(r.p_value, 1e-3) << r.Describe();
  EXPECT_NEAR(r.pdf_integral, 1.0, 1e-3);
}

TEST(SquareToUniformCone, StaysInsideWithUniformCosine) {
  // Uniform over the cap ⇔ cos θ uniform in [cos_max, 1] and φ uniform.
  Sampler s(9, 9, 9, 9);
  const float cos_max = 0.99f;
  constexpr int kN = 200000;
  double sum = 0, sum_x = 0;
  for (int i = 0; i < kN; ++i) {
    Vec3 w = SquareToUniformCone(s.Next2D(), cos_max);
    ASSERT_GE(w.z, cos_max - 1e-6f);
    ASSERT_NEAR(Length(w), 1.f, 1e-5f);
    sum += w.z;
    sum_x += w.x;
  }
  double sd = (1 - cos_max) / std::sqrt(12.0 * kN);
  EXPECT_NEAR(sum / kN, (1 + cos_max) / 2, 5 * sd);
  EXPECT_NEAR(sum_x / kN, 0, 5 * std::sqrt(1 - cos_max * cos_max) / std::sqrt(2.0 * kN));
  EXPECT_NEAR(UniformConePdf(cos_max), 1 / (2 * kPi * (1 - cos_max)), 1e-3f);
}

TEST(Distribution1D, SamplesInProportionAndSkipsEmptyBins) {
  std::vector<float> w = {1, 0, 3, 0, 0, 4};
  Distribution1D d(w);
  EXPECT_NEAR(d.Pmf(2), 3.f / 8, 1e-6f);
  std::vector<int> count(w.size(), 0);
  Sampler s(1, 1, 1, 1);
  for (int i = 0; i < 80000; ++i) count[d.Sample(s.Next1D())]++;
  EXPECT_EQ(count[1] + count[3] + count[4], 0);
  EXPECT_NEAR(count[5] / 80000.0, 0.5, 0.01);
  EXPECT_EQ(d.Sample(0.f), 0u);
  EXPECT_EQ(d.Sample(0x1.fffffep-1f), 5u);
}

TEST(Distribution1D, AllZeroWeightsStayDefined) {
  std::vector<float> w = {0, 0, 0};
  Distribution1D d(w);
  EXPECT_LT(d.Sample(0.7f), 3u);
  EXPECT_EQ(d.total(), 0);
}

TEST(Distribution2D, PdfIntegratesToOneAndMatchesSampling) {
  std::vector<float> w(8 * 4);
  for (int i = 0; i < 32; ++i) w[i] = float((i * 7) % 5);
  Distribution2D d(w, 8, 4);
  double integral = 0;
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) integral += d.Pdf(Vec2((x + 0.5f) / 8, (y + 0.5f) / 4)) / 32;
  EXPECT_NEAR(integral, 1.0, 1e-5);
  Sampler s(2, 2, 2, 2);
  for (int i = 0; i < 1000; ++i) {
    float pdf;
    Vec2 uv = d.Sample(s.Next2D(), &pdf);
    EXPECT_NEAR(pdf, d.Pdf(uv), 1e-4f * pdf);
    EXPECT_GT(pdf, 0);
  }
}

}  // namespace
}  // namespace bdlc
