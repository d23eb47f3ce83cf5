// Cube-map bounds: the cells' cones contain their directions; a map built
// from a BSDF's cone bound is never below the BSDF, alone or merged and
// coarsened; and adaptivity makes it tight away from a sharp lobe.
#include <gtest/gtest.h>

#include "renderer/core/frame.h"
#include "renderer/core/rng.h"
#include "renderer/lightcuts/cube_map_bound.h"
#include "renderer/sampling/warp.h"
#include "tests/support/bsdf_cases.h"

namespace bdlc {
namespace {

// The geometry id of the cell holding direction d at `level`.
uint32_t CellOf(const Vec3& d, int level) {
  int a = std::abs(d.x) >= std::abs(d.y) && std::abs(d.x) >= std::abs(d.z) ? 0
          : std::abs(d.y) >= std::abs(d.z)                                 ? 1
                                                                           : 2;
  int face = 2 * a + (d[a] < 0);
  float u = d[(a + 1) % 3] / std::abs(d[a]), v = d[(a + 2) % 3] / std::abs(d[a]);
  uint32_t n = 1u << level;
  uint32_t i = std::min(n - 1, uint32_t((u + 1) * 0.5f * float(n)));
  uint32_t j = std::min(n - 1, uint32_t((v + 1) * 0.5f * float(n)));
  uint32_t m = 0;
  for (int b = 0; b < level; ++b) m |= ((i >> b) & 1u) << (2 * b) | ((j >> b) & 1u) << (2 * b + 1);
  uint32_t id = uint32_t(face), per_face = 1;
  for (int l = 0; l < level; ++l) id = CubeMapFirstChildId(id, l);  // first cell of the face
  for (int l = 0; l < level; ++l) per_face *= 4;
  return id + m;
}

TEST(CubeMapBound, CellConesContainTheirDirections) {
  Sampler s(1, 1, 1, 1);
  for (int i = 0; i < 100000; ++i) {
    Vec3 d = SquareToUniformSphere(s.Next2D());
    for (int level = 0; level <= CubeMapBound::kMaxLevel; ++level) {
      const Cone& c = CubeMapCellCone(CellOf(d, level));
      ASSERT_GE(Dot(c.axis, d), c.cos_half - 1e-6f) << "level " << level << " direction " << i;
    }
  }
  // Children tile their parent.
  for (uint32_t id = 0; id < 6; ++id) {
    const Cone& parent = CubeMapCellCone(id);
    for (uint32_t k = 0; k < 4; ++k) {
      const Cone& child = CubeMapCellCone(CubeMapFirstChildId(id, 0) + k);
      EXPECT_GT(Dot(parent.axis, child.axis), 0.7f);
      EXPECT_LT(child.Half(), parent.Half());
    }
  }
}

class CubeMapBsdfTest : public ::testing::TestWithParam<test::BsdfCase> {};

// The map of one BSDF for a fixed wo, over world = local directions.
CubeMapBound MapOf(const Bsdf& bsdf, const Vec3& wo, int cells) {
  BsdfContext ctx{{0.5f, 0.5f}, Transport::kRadiance};
  return CubeMapBound::Build([&](const Cone& c) { return bsdf.MaxEvalOverCone(wo, c, ctx); }, cells);
}

TEST_P(CubeMapBsdfTest, NeverBelowTheBsdfAloneOrMerged) {
  if (GetParam().transmits) GTEST_SKIP() << "reflection lobes only";
  std::shared_ptr<Bsdf> bsdf = GetParam().make();
  BsdfContext ctx{{0.5f, 0.5f}, Transport::kRadiance};
  Sampler s(3, 1, 4, 1);
  int violations = 0;
  for (int config = 0; config < 12; ++config) {
    Vec3 wo1 = SquareToUniformHemisphere(s.Next2D()), wo2 = SquareToUniformHemisphere(s.Next2D());
    CubeMapBound a = MapOf(*bsdf, wo1, 96), b = MapOf(*bsdf, wo2, 64);
    CubeMapBound m = CubeMapBound::Max(a, b, 48);  // merged, then coarsened below both
    ASSERT_LE(m.cells(), 48u);
    for (int i = 0; i < 20000; ++i) {
      Vec3 wi = SquareToUniformSphere(s.Next2D());
      if (i % 2) {
        // Around the mirror directions, where the lobes peak.
        Vec3 mirror = i % 4 == 1 ? Vec3(-wo1.x, -wo1.y, wo1.z) : Vec3(-wo2.x, -wo2.y, wo2.z);
        Frame f = Frame::FromNormal(mirror);
        wi = Normalize(f.ToWorld(SquareToUniformCone(s.Next2D(), std::cos(3 * GetParam().lobe_width))));
      }
      float f1 = bsdf->Eval(wo1, wi, ctx).Max(), f2 = bsdf->Eval(wo2, wi, ctx).Max();
      Cone point = Cone::FromAngle(wi, 0);
      float ba = a.MaxOver(point), bm = m.MaxOver(point);
      if ((f1 > ba * 1.001f + 1e-6f || std::max(f1, f2) > bm * 1.001f + 1e-6f) && ++violations < 5)
        ADD_FAILURE() << fmt::format("wi {}: f {} {} > bound {} (merged {})", wi, f1, f2, ba, bm);
      // Over a cone: the bound of the cone covers its axis direction's value.
      Cone wide = Cone::FromAngle(wi, 0.05f + 0.3f * s.Next1D());
      ASSERT_GE(m.MaxOver(wide), bm);
    }
  }
  EXPECT_EQ(violations, 0);
}

INSTANTIATE_TEST_SUITE_P(Bsdfs, CubeMapBsdfTest, ::testing::ValuesIn(test::Cases()),
                         [](const auto& info) { return info.param.name; });

TEST(CubeMapBound, AdaptiveCellsAreTightAwayFromASharpLobe) {
  // Phong n = 1e4 seen from 30°: the lobe is ~1° wide. A 128-cell adaptive
  // map bounds at most a small part of the sphere above a tenth of the peak;
  // the six faces alone bound a whole face at the peak.
  std::shared_ptr<Bsdf> bsdf;
  for (const auto& c : test::Cases())
    if (c.name.find("Phong") != std::string::npos && c.lobe_width < 0.05f) bsdf = c.make();
  ASSERT_TRUE(bsdf) << "the cases have a sharp Phong";
  Vec3 wo = Normalize(Vec3(0.5f, 0, 0.866f));
  CubeMapBound fine = MapOf(*bsdf, wo, 128), coarse = MapOf(*bsdf, wo, 6);
  float peak = fine.Max();
  Sampler s(2, 7, 1, 8);
  int above_fine = 0, above_coarse = 0, n = 100000;
  for (int i = 0; i < n; ++i) {
    Cone point = Cone::FromAngle(SquareToUniformSphere(s.Next2D()), 0);
    above_fine += fine.MaxOver(point) > 0.1f * peak;
    above_coarse += coarse.MaxOver(point) > 0.1f * peak;
  }
  EXPECT_LT(double(above_fine) / n, 0.01);
  EXPECT_GT(double(above_coarse) / n, 0.1);
  EXPECT_LE(fine.cells(), 128u);
  EXPECT_LE(fine.bytes(), 128 * 8u);
}

TEST(CubeMapBound, EmptyMapBoundsNothingAndMergesAsTheOther) {
  CubeMapBound empty;
  EXPECT_EQ(empty.MaxOver(Cone::Sphere()), 0.f);
  CubeMapBound one = CubeMapBound::Build([](const Cone&) { return 2.f; }, 6);
  EXPECT_EQ(CubeMapBound::Max(empty, one, 6).MaxOver(Cone::FromAngle(Vec3(0, 1, 0), 0)), 2.f);
  EXPECT_EQ(one.Max(), 2.f);
}

}  // namespace
}  // namespace bdlc
