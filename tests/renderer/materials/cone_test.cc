// The trigonometry-free cone tests agree with the same tests done on angles,
// for cones of every width up to the whole sphere.
#include <gtest/gtest.h>

#include "renderer/core/rng.h"
#include "renderer/materials/cone_bound.h"
#include "renderer/sampling/warp.h"

namespace bdlc {
namespace {

// A random cone (any width), a random direction, and the angle between the
// direction and the cone computed on angles.
struct Case {
  Vec3 axis, d;
  float half;
  Cone cone;
  float gap;
};
Case RandomCase(Sampler& s) {
  Vec3 axis = SquareToUniformSphere(s.Next2D()), d = SquareToUniformSphere(s.Next2D());
  float half = kPi * s.Next1D();
  return {axis, d, half, Cone::FromAngle(axis, half), std::max(0.f, AngleBetween(axis, d) - half)};
}

TEST(Cone, MaxCosAndMinAngleMatchTheAngleFormulas) {
  Sampler s(1, 2, 3, 4);
  for (int i = 0; i < 100000; ++i) {
    auto [axis, d, half, c, gap] = RandomCase(s);
    ASSERT_NEAR(MinAngleTo(c, d), gap, 2e-5f) << i;
    ASSERT_NEAR(MaxCosTo(c, d), gap >= 0.5f * kPi ? 0.f : std::cos(gap), 2e-5f) << i;
    ASSERT_NEAR(c.Half(), half, 2e-5f);
  }
}

TEST(Cone, WideningAddsAnglesAndSaturatesAtTheSphere) {
  Sampler s(4, 3, 2, 1);
  for (int i = 0; i < 100000; ++i) {
    float h = kPi * s.Next1D(), e = kPi * s.Next1D();
    Cone c = Cone::FromAngle(Vec3(0, 0, 1), h).Widened(Cone::FromAngle(Vec3(1, 0, 0), e));
    if (h + e >= kPi + 1e-5f) {
      ASSERT_TRUE(c.IsSphere()) << h << " + " << e;
    } else if (h + e < kPi - 1e-5f) {
      ASSERT_NEAR(c.Half(), h + e, 3e-5f) << h << " + " << e;
    }
  }
  EXPECT_TRUE(Cone::Sphere().Widened(Cone::Sphere()).IsSphere());
  EXPECT_TRUE(Cone::FromAngle(Vec3(0, 0, 1), 0.5f * kPi)
                  .Widened(Cone::FromAngle(Vec3(0, 0, 1), 0.5f * kPi))
                  .IsSphere());
  EXPECT_EQ(MaxCosTo(Cone::Sphere(), Vec3(0, 0, -1)), 1.f);
}

TEST(Cone, UnionContainsBothCones) {
  Sampler s(9, 9, 9, 9);
  for (int i = 0; i < 20000; ++i) {
    Cone a = Cone::FromAngle(SquareToUniformSphere(s.Next2D()), 0.5f * kPi * s.Next1D());
    Cone b = Cone::FromAngle(SquareToUniformSphere(s.Next2D()), i % 10 ? 0.f : kPi * s.Next1D());
    Cone u = ConeUnion(a, b);
    if (AngleBetween(a.axis, b.axis) + a.Half() + b.Half() < 1.9f * kPi) {
      ASSERT_FALSE(u.IsSphere());
    }
    if (u.IsSphere()) continue;
    for (const Cone& c : {a, b}) {
      // Every direction of c: its axis and its boundary toward and away from u's axis.
      ASSERT_LE(AngleBetween(u.axis, c.axis) + c.Half(), u.Half() + 1e-5f) << i;
    }
  }
}

TEST(Cone, CosRangeMatchesTheAngleFormulas) {
  Sampler s(6, 6, 6, 6);
  for (int i = 0; i < 100000; ++i) {
    Vec3 axis = SquareToUniformSphere(s.Next2D()), d = SquareToUniformSphere(s.Next2D());
    float half = kPi * s.Next1D();
    float theta = AngleBetween(axis, d), lo, hi;
    CosRangeTo(Cone::FromAngle(axis, half), d, &lo, &hi);
    ASSERT_NEAR(hi, std::cos(std::max(0.f, theta - half)), 2e-5f) << i;
    ASSERT_NEAR(lo, std::cos(std::min(kPi, theta + half)), 2e-5f) << i;
  }
}

TEST(Cone, MinAngleTan2AndHalfVectorCosineMatchTheAngleFormulas) {
  Sampler s(8, 8, 8, 8);
  for (int i = 0; i < 100000; ++i) {
    auto [axis, d, half, c, gap] = RandomCase(s);
    float t2 = MinAngleTan2(c, d);
    if (gap < 0.5f * kPi - 1e-3f) {
      float expect = Sqr(std::tan(gap));
      ASSERT_NEAR(t2, expect, 1e-3f * (1 + expect)) << i;
    } else if (gap > 0.5f * kPi + 1e-3f) {
      ASSERT_EQ(t2, kInfinity) << i;
    }
    Cone h;
    float cos_d;
    float theta_d = 0.5f * (AngleBetween(d, axis) + half);
    if (HalfVectorCone(d, c, &h, &cos_d)) {
      ASSERT_LT(theta_d, 0.49f * kPi + 1e-4f);
      ASSERT_NEAR(cos_d, std::cos(theta_d), 1e-4f) << i;
    } else {
      ASSERT_GT(theta_d, 0.49f * kPi - 1e-4f) << i;
    }
  }
}

TEST(Cone, MinAngleHalfTan2MatchesTheAngleFormula) {
  Sampler s(9, 9, 9, 9);
  for (int i = 0; i < 100000; ++i) {
    auto [axis, d, half, c, gap] = RandomCase(s);
    float expect = gap < 0.5f * kPi ? Sqr(std::tan(0.5f * gap)) : 1.f;
    ASSERT_NEAR(MinAngleHalfTan2(c, d), expect, 1e-4f * (1 + expect)) << i;
  }
  // Tiny angles keep their precision (sharp lobes multiply them by 10^4).
  Cone tiny = Cone::FromAngle(Vec3(0, 0, 1), 1e-4f);
  Vec3 d(std::sin(3e-4f), 0, std::cos(3e-4f));
  EXPECT_NEAR(MinAngleHalfTan2(tiny, d), Sqr(std::tan(1e-4f)), 1e-3f * Sqr(1e-4f));
}

TEST(Cone, GaussianOverCos4IsBoundedByAGaussian) {
  // exp(−t/α²)(1 + t)² ≤ scale · exp(−rate t) for all t ≥ 0, and reaches it
  // (to 1 %) somewhere: the bound is the tightest of its form at its rate.
  for (float alpha : {0.005f, 0.05f, 0.3f, 0.5f, 0.6f, 1.f, 3.f}) {
    GaussianLobe g = GaussianOverCos4AsGaussian(alpha);
    ASSERT_GE(g.rate, 0);
    double best = 0;
    for (int k = 0; k <= 200000; ++k) {
      double t = 1e-4 * k * (1 + 100 * alpha * alpha);
      double v = std::exp(-t / (alpha * alpha)) * Sqr(1 + t);
      double b = g.scale * std::exp(-double(g.rate) * t);
      ASSERT_LE(v, b * (1 + 1e-6)) << "alpha " << alpha << " t " << t;
      best = std::max(best, v / b);
    }
    EXPECT_GE(best, 0.99) << "alpha " << alpha;
  }
}

TEST(Cone, FromSineIsAtMostAHemisphere) {
  EXPECT_NEAR(Cone::FromSine(Vec3(0, 0, 1), 0.5f).Half(), kPi / 6, 1e-6f);
  EXPECT_NEAR(Cone::FromSine(Vec3(0, 0, 1), 2.f).Half(), 0.5f * kPi, 1e-6f);
  EXPECT_EQ(Cone::FromSine(Vec3(0, 0, 1), -1.f).Half(), 0.f);
}

}  // namespace
}  // namespace bdlc

namespace bdlc {
namespace {

TEST(Cone, AHalfAngleOfPiOrMoreIsTheSphereWithItsAngle) {
  // sin(float π) < 0 must not turn the half angle into −π.
  for (float half : {kPi, 3.5f, 10.f}) {
    Cone c = Cone::FromAngle(Vec3(0, 0, 1), half);
    EXPECT_TRUE(c.IsSphere());
    EXPECT_GE(c.sin_half, 0);
    EXPECT_FLOAT_EQ(c.Half(), kPi);
  }
}

}  // namespace
}  // namespace bdlc
