// The gather tree: every VPS in one leaf, boxes and strengths consistent,
// representatives drawn in proportion to strength, and a child's
// representative equal to its parent's when the descent passes through it.
#include <gtest/gtest.h>

#include "renderer/lightcuts/gather_tree.h"
#include "renderer/materials/diffuse.h"
#include "renderer/textures/texture.h"
#include "tests/support/chi_square.h"

namespace bdlc {
namespace {

std::vector<Vps> LineOfVps(const Bsdf* bsdf, int n) {
  std::vector<Vps> vps(n);
  for (int i = 0; i < n; ++i) {
    vps[i].hit.p = Vec3(float(i), 0.1f * float(i % 3), 0);
    vps[i].hit.ng = Vec3(0, 0, 1);
    vps[i].hit.frame = Frame::FromNormal(Vec3(0, 0, 1));
    vps[i].hit.bsdf = bsdf;
    vps[i].wo = Vec3(0, 0, 1);
    vps[i].S = Color(float(1 + i * i % 7));  // strengths 1..7, uneven
    vps[i].alpha_m = 0.5f;
  }
  return vps;
}

TEST(GatherTree, NodesCoverTheirVpsWithSummedStrength) {
  Diffuse diffuse(MakeConstant(Color(0.5f)));
  std::vector<Vps> vps = LineOfVps(&diffuse, 37);
  GatherTree tree(vps, 5);
  const auto& nodes = tree.nodes();
  std::vector<int> seen(vps.size(), 0);
  for (const GatherNode& n : nodes) {
    Color sum;
    for (uint32_t k = n.first; k < n.first + n.count; ++k) {
      const Vps& v = vps[tree.order()[k]];
      sum += v.S;
      for (int a = 0; a < 3; ++a) {
        EXPECT_LE(n.lo[a], v.hit.p[a]);
        EXPECT_GE(n.hi[a], v.hit.p[a]);
      }
    }
    EXPECT_NEAR(n.S.r, sum.r, 1e-4f * sum.r);
    if (n.leaf) seen[n.rep]++;
    // Lambertian members: the cosine-lobe constant ρ/π over α.
    EXPECT_NEAR(n.m_cos, 0.5f * kInvPi / 0.5f, 1e-6f);
    EXPECT_EQ(n.glossy_count, 0u);
  }
  for (int c : seen) EXPECT_EQ(c, 1);
}

TEST(GatherTree, RepresentativesAreDrawnInProportionToStrength) {
  Diffuse diffuse(MakeConstant(Color(0.5f)));
  std::vector<Vps> vps = LineOfVps(&diffuse, 12);
  GatherTree tree(vps, 9);
  std::vector<double> count(vps.size(), 0);
  constexpr uint32_t kSalts = 60000;
  for (uint32_t salt = 0; salt < kSalts; ++salt) count[tree.Representative(tree.root(), salt)]++;
  double total = 0, chi2 = 0;
  for (const Vps& v : vps) total += v.S.Luminance();
  for (size_t i = 0; i < vps.size(); ++i) {
    double e = kSalts * vps[i].S.Luminance() / total;
    chi2 += (count[i] - e) * (count[i] - e) / e;
  }
  EXPECT_GT(test::ChiSquarePValue(chi2, int(vps.size()) - 1), 1e-3) << "chi2 " << chi2;
  // The descent from the root passes through one child, whose
  // representative for the same salt is the root's.
  const GatherNode& root = tree.nodes()[tree.root()];
  for (uint32_t salt = 0; salt < 500; ++salt) {
    uint32_t rep = tree.Representative(tree.root(), salt);
    int holding = 0;
    for (uint32_t child : {root.left, root.right}) holding += tree.Representative(child, salt) == rep;
    EXPECT_EQ(holding, 1) << salt;
  }
}

}  // namespace
}  // namespace bdlc
