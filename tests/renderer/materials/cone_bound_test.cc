// MaxEvalOverCone is conservative: over random incident directions and
// random cones (1e-4 rad to 1.5 rad, aimed at the lobe or anywhere), no
// direction sampled inside the cone exceeds the bound — millions of samples,
// extreme gloss included — and the bound is finite and tight enough to be
// useful for small cones away from grazing.
#include <gtest/gtest.h>

#include "renderer/core/frame.h"
#include "renderer/core/rng.h"
#include "renderer/materials/cone_bound.h"
#include "renderer/sampling/warp.h"
#include "tests/support/bsdf_cases.h"

namespace bdlc {
namespace {

class ConeBoundTest : public ::testing::TestWithParam<test::BsdfCase> {};

TEST_P(ConeBoundTest, NoSampleExceedsTheBound) {
  std::shared_ptr<Bsdf> bsdf = GetParam().make();
  BsdfContext ctx{{0.5f, 0.5f}, Transport::kRadiance};
  Sampler s(77, 1, 2, 3);
  const float kHalves[] = {1e-4f, 1e-3f, 0.01f, 0.05f, 0.2f, 0.6f, 1.5f};
  int finite_small = 0, small = 0, violations = 0;
  for (int config = 0; config < 300; ++config) {
    Vec3 wo = SquareToUniformHemisphere(s.Next2D());
    if (GetParam().transmits && config % 3 == 0) wo.z = -wo.z;
    Vec3 mirror(-wo.x, -wo.y, wo.z);
    Vec3 axis = config % 2 ? mirror : SquareToUniformSphere(s.Next2D());
    if (config % 4 == 1) {
      // Near the mirror direction, offset by up to a few lobe widths.
      Frame f = Frame::FromNormal(mirror);
      Vec2 u = s.Next2D();
      float off = GetParam().lobe_width * 3 * u.x;
      axis = f.ToWorld(Vec3(std::sin(off) * std::cos(6.28f * u.y), std::sin(off) * std::sin(6.28f * u.y),
                            std::cos(off)));
    }
    float half = kHalves[config % 7];
    float bound = bsdf->MaxEvalOverCone(wo, Cone::FromAngle(axis, half), ctx);
    ASSERT_FALSE(std::isnan(bound));
    ASSERT_GE(bound, 0);
    Frame f = Frame::FromNormal(axis);
    float cos_half = std::cos(half);
    float axis_value = bsdf->Eval(wo, axis, ctx).Max();
    for (int i = 0; i < 4000; ++i) {
      // Uniform in the cone, plus its boundary circle.
      Vec3 local = i < 3500 ? SquareToUniformCone(s.Next2D(), cos_half)
                            : SquareToUniformCone(Vec2(1.f, s.Next1D()), cos_half);
      Vec3 wi = Normalize(f.ToWorld(local));
      float v = bsdf->Eval(wo, wi, ctx).Max();
      if (v > bound * 1.001f + 1e-6f) {
        if (++violations < 5)
          ADD_FAILURE() << fmt::format("wo {} axis {} half {}: Eval({}) = {} > bound {}", wo, axis,
                                       half, wi, v, bound);
      }
    }
    if (half <= 0.01f && wo.z > 0.3f && axis.z > 0.5f && !GetParam().transmits) {
      ++small;
      if (std::isfinite(bound)) {
        ++finite_small;
        // Tight: within a few times the value at the axis for tiny cones.
        // Anisotropic lobes are bounded by their widest roughness: loose.
        bool anisotropic = GetParam().name.find("Anisotropic") != std::string::npos;
        if (half <= 1e-4f && !anisotropic) {
          EXPECT_LE(bound, 4 * axis_value + 1e-3f) << fmt::format("wo {} axis {}", wo, axis);
        }
      }
    }
  }
  EXPECT_EQ(violations, 0);
  EXPECT_EQ(finite_small, small) << "bounds must be finite for small cones away from grazing";
}

INSTANTIATE_TEST_SUITE_P(Materials, ConeBoundTest, ::testing::ValuesIn(test::Cases()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace bdlc
