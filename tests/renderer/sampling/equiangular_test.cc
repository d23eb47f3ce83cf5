// Equiangular sampling along a ray toward a point: its density integrates
// to one over the segment, its samples follow it (χ² over bins in t), and
// a ray through the point has no sampler.
#include "renderer/sampling/equiangular.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/core/rng.h"

namespace bdlc {
namespace {

struct Case {
  const char* name;
  Vec3 light;
  float length;
};
// The ray: from the origin along +x.
const Case kCases[] = {
    {"beside the middle", {2, 0.3f, 0}, 4},
    {"very near the ray", {1, 1e-3f, 0}, 3},
    {"behind the origin", {-1, 0.5f, 0.2f}, 2},
    {"beyond the end", {5, 0, 1}, 2},
    {"far away", {0.5f, 100, 0}, 1},
};

// ∫ pdf over [a, b] by Simpson's rule on n intervals.
double Integrate(const Equiangular& e, double a, double b, int n = 20000) {
  double h = (b - a) / n, sum = e.Pdf(float(a)) + e.Pdf(float(b));
  for (int i = 1; i < n; ++i) sum += e.Pdf(float(a + i * h)) * (i % 2 ? 4 : 2);
  return sum * h / 3;
}

TEST(Equiangular, DensityIntegratesToOneOverTheSegment) {
  for (const Case& c : kCases) {
    auto e = Equiangular::Toward(Vec3(0), Vec3(1, 0, 0), c.length, c.light);
    ASSERT_TRUE(e) << c.name;
    // Near the foot the density peaks at 1/(h (θ_b − θ_a)): finer steps there.
    double foot = std::clamp(double(c.light.x), 0.0, double(c.length));
    double total = Integrate(*e, 0, foot, 200000) + Integrate(*e, foot, c.length, 200000);
    EXPECT_NEAR(total, 1, 1e-4) << c.name;
  }
  // An unbounded segment: the tail beyond 10^4 holds about h / 10^4 of it.
  auto e = Equiangular::Toward(Vec3(0), Vec3(1, 0, 0), kInfinity, Vec3(1, 0.5f, 0));
  ASSERT_TRUE(e);
  double total = Integrate(*e, 0, 1, 20000) + Integrate(*e, 1, 100, 200000) + Integrate(*e, 100, 1e4, 200000);
  EXPECT_NEAR(total, 1, 1e-4);
}

TEST(Equiangular, SamplesFollowTheDensity) {
  for (const Case& c : kCases) {
    auto e = Equiangular::Toward(Vec3(0), Vec3(1, 0, 0), c.length, c.light);
    ASSERT_TRUE(e) << c.name;
    constexpr int kBins = 50, kSamples = 200000;
    std::vector<double> observed(kBins, 0);
    Sampler s(3, 1, 4, 1);
    for (int i = 0; i < kSamples; ++i) {
      float t = e->Sample(s.Next1D());
      ASSERT_GE(t, 0.f) << c.name;
      ASSERT_LE(t, c.length) << c.name;
      observed[std::min(kBins - 1, int(t / c.length * kBins))] += 1;
    }
    // Pearson's χ² over the bins with enough expected samples (the rest pooled).
    double chi2 = 0, pooled_obs = 0, pooled_exp = 0;
    int dof = -1;
    for (int b = 0; b < kBins; ++b) {
      double lo = double(c.length) * b / kBins, hi = double(c.length) * (b + 1) / kBins;
      double expected = kSamples * Integrate(*e, lo, hi, 2000);
      if (expected < 5) {
        pooled_obs += observed[b], pooled_exp += expected;
        continue;
      }
      chi2 += (observed[b] - expected) * (observed[b] - expected) / expected;
      ++dof;
    }
    if (pooled_exp >= 5) chi2 += (pooled_obs - pooled_exp) * (pooled_obs - pooled_exp) / pooled_exp, ++dof;
    ASSERT_GT(dof, 5) << c.name;
    // Wilson–Hilferty: the χ² quantile at p = 10⁻⁴ is about dof (1 − 2/(9 dof) + 3.72 sqrt(2/(9 dof)))³.
    double k = dof, limit = k * std::pow(1 - 2 / (9 * k) + 3.72 * std::sqrt(2 / (9 * k)), 3);
    EXPECT_LT(chi2, limit) << c.name << ": χ² " << chi2 << " with " << dof << " degrees of freedom";
  }
}

TEST(Equiangular, ARayThroughTheLightHasNoSampler) {
  EXPECT_FALSE(Equiangular::Toward(Vec3(0), Vec3(1, 0, 0), 4, Vec3(2, 0, 0)));
  EXPECT_FALSE(Equiangular::Toward(Vec3(0), Vec3(1, 0, 0), 0, Vec3(2, 1, 0))) << "an empty segment";
  EXPECT_TRUE(Equiangular::Toward(Vec3(0), Vec3(1, 0, 0), 4, Vec3(2, 1e-3f, 0)));
}

TEST(Equiangular, ARayMeetsACuttoffConeInTheIntervalFound) {
  // Random rays and cones (half angles 5°–80°): every t on the ray is
  // inside the cone iff it lies in the interval (away from its ends by a
  // hair), and rays that miss get none.
  Sampler s(8, 2, 0, 0);
  auto unit = [&] {
    Vec2 u = s.Next2D();
    float z = 1 - 2 * u.x, r = std::sqrt(std::max(0.f, 1 - z * z)), phi = 2 * 3.14159265f * u.y;
    return Vec3(r * std::cos(phi), r * std::sin(phi), z);
  };
  int hits = 0, misses = 0;
  for (int k = 0; k < 3000; ++k) {
    Vec3 o = (Vec3(s.Next1D(), s.Next1D(), s.Next1D()) - Vec3(0.5f)) * 4.f, d = unit(), axis = unit();
    float half = (5 + 75 * s.Next1D()) * 3.14159265f / 180, t_max = k % 5 == 0 ? kInfinity : 6 * s.Next1D();
    Vec3 apex(0.2f, -0.1f, 0.3f);
    auto in = RayInCone(o, d, t_max, apex, axis, std::cos(half));
    float span = std::isinf(t_max) ? 40.f : t_max;
    for (int i = 0; i < 200; ++i) {
      float t = span * (i + 0.5f) / 200;
      Vec3 v = o + d * t - apex;
      float len = std::sqrt(Dot(v, v));
      double margin = double(Dot(v, axis)) - std::cos(half) * len;
      if (std::abs(margin) < 1e-4 * len) continue;  // on the surface: either way
      bool inside = margin > 0;
      if (!in) {
        ASSERT_FALSE(inside) << "ray " << k << " at t " << t << " is inside a cone it was said to miss";
        continue;
      }
      bool within = t >= in->first * (1 - 1e-5f) - 1e-6f && t <= in->second * (1 + 1e-5f) + 1e-6f;
      ASSERT_EQ(inside, within) << "ray " << k << " at t " << t << ", interval [" << in->first << ", " << in->second << "]";
    }
    (in ? hits : misses)++;
  }
  EXPECT_GT(hits, 300);
  EXPECT_GT(misses, 300);
}

}  // namespace
}  // namespace bdlc
