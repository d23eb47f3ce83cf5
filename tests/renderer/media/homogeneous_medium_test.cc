// A homogeneous medium against closed forms (MEDIA.md §5.1): exact
// transmittance through a slab at several angles, and the free-flight
// sampler's two outcomes as unbiased estimators of what they stand for,
// gray and RGB (balance), down to extreme optical depths.
#include <cmath>
#include <memory>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "renderer/core/rng.h"
#include "renderer/media/homogeneous_medium.h"
#include "renderer/media/isotropic_phase.h"

namespace bdlc {
namespace {

HomogeneousMedium Make(Color sigma_t, Color albedo) {
  return HomogeneousMedium(sigma_t, albedo, std::make_unique<IsotropicPhase>());
}

const Vec3 kO(0, 0, 0), kD(0, 0, 1);

TEST(HomogeneousMedium, SlabTransmittanceIsExactPerChannel) {
  const float L = 2.5f;
  HomogeneousMedium m = Make(Color(0.5f, 1, 2) / L, Color(0.8f));
  Sampler s(1, 2, 3, 4);
  for (float cos_theta : {1.f, 0.5f, 0.1f}) {
    float length = L / cos_theta;
    Color tr = m.Transmittance(kO, kD, length, s);
    Color tw = m.WeightTransmittance(kO, kD, length);
    for (int c = 0; c < 3; ++c) {
      double expect = std::exp(-double(Color(0.5f, 1, 2)[c]) / cos_theta);
      EXPECT_NEAR(tr[c], expect, 1e-6 * expect + 1e-12) << c << " cos " << cos_theta;
      EXPECT_EQ(tr[c], tw[c]);
    }
  }
  // Nothing absorbs in a channel with σ_t = 0, even over an infinite segment.
  HomogeneousMedium clear = Make(Color(0, 1, 0), Color(1));
  Color inf = clear.Transmittance(kInfinity);
  EXPECT_EQ(inf.r, 1);
  EXPECT_EQ(inf.g, 0);
}

// Mean and standard error of `n` draws of a per-channel value (summed in
// double: a float sum of 10⁵ values drifts by more than the error).
struct Estimate {
  double mean[3], err[3];
};
template <class F>
Estimate Average(int n, F draw) {
  double sum[3] = {}, sum2[3] = {};
  for (int i = 0; i < n; ++i) {
    Color v = draw(i);
    for (int c = 0; c < 3; ++c) {
      sum[c] += v[c];
      sum2[c] += double(v[c]) * v[c];
    }
  }
  Estimate e;
  for (int c = 0; c < 3; ++c) {
    e.mean[c] = sum[c] / n;
    e.err[c] = std::sqrt(std::max(0.0, sum2[c] / n - e.mean[c] * e.mean[c]) / n);
  }
  return e;
}

// E[weight · 1{passed}] = e^{−σ_c ℓ} and E[weight · 1{scattered}] =
// σ_s,c/σ_t,c · (1 − e^{−σ_c ℓ}) per channel (the medium vertices' total).
void ExpectUnbiased(Color sigma_t, Color albedo, float length) {
  HomogeneousMedium m = Make(sigma_t, albedo);
  Sampler s(11, 12, uint64_t(length * 1000), 0);
  const int n = 200000;
  int nonfinite = 0, out_of_range = 0;
  MediumSample last;
  Estimate passed = Average(n, [&](int) {
    last = m.SampleDistance(kO, kD, length, s);
    if (!last.weight.IsFinite() || !std::isfinite(last.pdf)) ++nonfinite;
    if (last.scattered && !(last.t >= 0 && last.t < length)) ++out_of_range;
    return last.scattered ? Color() : last.weight;
  });
  Estimate scattered = Average(n, [&](int) {
    MediumSample r = m.SampleDistance(kO, kD, length, s);
    return r.scattered ? r.weight : Color();
  });
  EXPECT_EQ(nonfinite, 0);
  EXPECT_EQ(out_of_range, 0);
  for (int c = 0; c < 3; ++c) {
    double tr = sigma_t[c] > 0 ? std::exp(-double(sigma_t[c]) * length) : 1.0;
    double scat = sigma_t[c] > 0 ? double(albedo[c]) * (1 - tr) : 0.0;
    std::string what = fmt::format("σ_t {} α {} ℓ {} channel {}", sigma_t, albedo, length, c);
    EXPECT_NEAR(passed.mean[c], tr, 4 * passed.err[c] + 1e-6) << "passed, " << what;
    EXPECT_NEAR(scattered.mean[c], scat, 4 * scattered.err[c] + 1e-6) << "scattered, " << what;
  }
}

TEST(HomogeneousMedium, FreeFlightIsUnbiasedGray) {
  for (float length : {0.1f, 1.f, 3.f}) ExpectUnbiased(Color(1.3f), Color(0.7f, 0.8f, 0.9f), length);
}

TEST(HomogeneousMedium, FreeFlightIsUnbiasedRgbBalance) {
  for (float length : {0.3f, 1.f, 4.f}) ExpectUnbiased(Color(0.6f, 1.0f, 1.6f), Color(0.8f), length);
  // A channel that does not interact at all.
  ExpectUnbiased(Color(0, 1, 2), Color(0.9f), 1.5f);
}

TEST(HomogeneousMedium, ExtremeOpticalDepthsStayFinite) {
  // σ_t·ℓ = 10⁴: always scattered, at the start; 10⁻⁶: almost always passed.
  ExpectUnbiased(Color(1e4f), Color(0.5f), 1);
  ExpectUnbiased(Color(1e4f, 1, 1e-6f), Color(0.5f), 1);
  ExpectUnbiased(Color(1e-6f), Color(0.5f), 1);
  HomogeneousMedium thin = Make(Color(1e-6f, 2e-6f, 3e-6f), Color(1));
  Sampler s(3, 3, 3, 3);
  for (int i = 0; i < 1000; ++i) {
    MediumSample r = thin.SampleDistance(kO, kD, kInfinity, s);
    ASSERT_TRUE(r.scattered) << "an infinite segment cannot be passed";
    ASSERT_TRUE(r.weight.IsFinite() && std::isfinite(r.t));
  }
}

TEST(HomogeneousMedium, GrayFlightsWeighByTheAlbedoExactly) {
  HomogeneousMedium m = Make(Color(2), Color(0.25f, 0.5f, 1));
  Sampler s(4, 4, 4, 4);
  for (int i = 0; i < 1000; ++i) {
    MediumSample r = m.SampleDistance(kO, kD, 1, s);
    if (r.scattered) {
      EXPECT_EQ(r.weight, Color(0.25f, 0.5f, 1));
      EXPECT_NEAR(r.pdf, 2 * std::exp(-2 * r.t), 1e-5);
    } else {
      EXPECT_EQ(r.weight, Color(1));
      EXPECT_NEAR(r.pdf, std::exp(-2.f), 1e-7);
    }
  }
}

}  // namespace
}  // namespace bdlc
