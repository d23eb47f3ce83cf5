// PackedUnit round-trips unit vectors within 1e-4 rad and the axes exactly.
#include "renderer/core/packed_unit.h"

#include <gtest/gtest.h>

#include "renderer/core/rng.h"
#include "renderer/materials/cone_bound.h"
#include "renderer/sampling/warp.h"

namespace bdlc {
namespace {

TEST(PackedUnit, RoundTripsWithinATenthOfAMilliradian) {
  Sampler s(5, 6, 7, 8);
  float worst = 0;
  for (int i = 0; i < 200000; ++i) {
    Vec3 v = SquareToUniformSphere(s.Next2D());
    if (i % 4 == 0) v = Normalize(Vec3(v.x, v.y, v.z * 1e-4f));  // near the fold
    Vec3 back = PackedUnit(v);
    worst = std::max(worst, AngleBetween(v, back));
    ASSERT_NEAR(Length(back), 1, 1e-6f);
  }
  EXPECT_LT(worst, 1e-4f);
}

TEST(PackedUnit, KeepsTheAxesExactly) {
  for (Vec3 a : {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1),
                 Vec3(0, 0, -1)}) {
    EXPECT_EQ(Vec3(PackedUnit(a)), a);
    EXPECT_EQ(Vec3(PackedUnit::FromBits(PackedUnit(a).bits())), a);
  }
}

}  // namespace
}  // namespace bdlc
