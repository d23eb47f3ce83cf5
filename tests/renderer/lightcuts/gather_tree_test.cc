// The gather tree: every VPS in one leaf, boxes and strengths consistent,
// representatives drawn among a node's members in proportion to strength,
// and the child holding a given member found.
#include <gtest/gtest.h>

#include "renderer/lightcuts/gather_tree.h"
#include "renderer/materials/diffuse.h"
#include "renderer/materials/ward.h"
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
    EXPECT_EQ(n.lobeless_count, 0u);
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
  // Every node draws among its own members only, and in proportion there too.
  for (uint32_t g = 0; g < tree.nodes().size(); ++g) {
    const GatherNode& n = tree.nodes()[g];
    std::vector<double> node_count(vps.size(), 0);
    for (uint32_t salt = 0; salt < 6000; ++salt) {
      uint32_t rep = tree.Representative(g, salt);
      uint32_t k = 0;
      while (k < n.count && tree.order()[n.first + k] != rep) ++k;
      ASSERT_LT(k, n.count) << "node " << g << " drew VPS " << rep << ", not a member";
      node_count[rep]++;
    }
    if (n.count < 2) continue;
    double node_total = 0, node_chi2 = 0;
    for (uint32_t k = 0; k < n.count; ++k) node_total += vps[tree.order()[n.first + k]].S.Luminance();
    for (uint32_t k = 0; k < n.count; ++k) {
      uint32_t v = tree.order()[n.first + k];
      double e = 6000 * vps[v].S.Luminance() / node_total;
      node_chi2 += (node_count[v] - e) * (node_count[v] - e) / e;
    }
    EXPECT_GT(test::ChiSquarePValue(node_chi2, int(n.count) - 1), 1e-4) << "node " << g;
  }
}

TEST(GatherTree, FoldsTheWeightBoundOfALaterVpsIntoItsMaterialBound) {
  // Sharp Ward gloss seen along its normal: M peaks near 10^2. As the first
  // VPS of its eye path the bound is M's; as a later one with Γ_j = 1 and
  // P_{j−1} = 1/4 (an eye subpath already spread, §4) it is
  // P_{j−1} min(M, Γ_j) ≤ 1/4, everywhere and over the whole sphere.
  Ward ward(MakeConstant(Color(0.03f)), MakeConstant(Color(0.22f)), 0.015f, 0.015f);
  std::vector<Vps> vps = LineOfVps(&ward, 4);
  for (Vps& v : vps) v.alpha_m = ward.Albedo(v.wo, {}).Max();
  GatherTree first(vps, 1);
  Cone peak{Vec3(0, 0, 1), std::cos(0.01f), std::sin(0.01f)};
  float m_first = MaxLobeMaterialOverCone(first.nodes()[first.root()], peak);
  EXPECT_GT(m_first, 50);
  for (Vps& v : vps) {
    v.weights.first = false;
    v.weights.gamma = 1;
    v.weights.p_prev = 0.25;
  }
  GatherTree later(vps, 1);
  const GatherNode& root = later.nodes()[later.root()];
  EXPECT_FLOAT_EQ(root.m_cap, 0.25f);
  EXPECT_LE(MaxLobeMaterialOverCone(root, peak), 0.25f);
  EXPECT_LE(MaxLobeMaterialOverCone(root, Cone::Sphere()), 0.25f);
  EXPECT_FLOAT_EQ(MaxMaterialOverCone(vps[0], Cone::Sphere()), 0.25f);
}

TEST(GatherTree, ChildHoldingFindsTheChildWithTheVps) {
  Diffuse diffuse(MakeConstant(Color(0.5f)));
  std::vector<Vps> vps = LineOfVps(&diffuse, 23);
  GatherTree tree(vps, 4);
  const auto& nodes = tree.nodes();
  for (uint32_t g = 0; g < nodes.size(); ++g) {
    if (nodes[g].leaf) continue;
    for (uint32_t k = nodes[g].first; k < nodes[g].first + nodes[g].count; ++k) {
      uint32_t v = tree.order()[k];
      const GatherNode& c = nodes[tree.ChildHolding(g, v)];
      EXPECT_TRUE(k >= c.first && k < c.first + c.count) << "node " << g << " VPS " << v;
    }
  }
}

}  // namespace
}  // namespace bdlc
