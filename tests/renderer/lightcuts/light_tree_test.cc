#include <map>

#include <gtest/gtest.h>

#include "renderer/core/error.h"
#include "renderer/frame/light_data_blob.h"
#include "renderer/lightcuts/light_tree.h"
#include "renderer/frame/vpl_frame.h"
#include "renderer/vpl/vpl_pass.h"
#include "renderer/vpl/vpl_terms.h"
#include "renderer/scene/loader/scene_loader.h"
#include "tests/support/chi_square.h"
#include "tests/support/test_scenes.h"

namespace bdlc {
namespace {

const Scene& Builtin() { return test::BuiltinScene(); }

VplSet BuiltinVpls(uint64_t n) { return TraceVpls(Builtin(), {.target_vpls = n, .seed = 7}); }

// Checks the subtree below `node`; returns its VPLs.
void Check(const LightTree& t, const std::vector<Vpl>& vpls, uint32_t node, std::vector<int>* seen) {
  const LightNode& n = t.nodes()[node];
  if (n.leaf) {
    ASSERT_LT(n.rep, vpls.size());
    (*seen)[n.rep]++;
    EXPECT_EQ(n.I, vpls[n.rep].I);
    return;
  }
  const LightNode& l = t.nodes()[LightTree::Left(node)];
  const LightNode& r = t.nodes()[n.right];
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(n.I[c], l.I[c] + r.I[c], 1e-5f * n.I[c]);
    EXPECT_LE(n.lo[c], std::min(l.lo[c], r.lo[c]));
    EXPECT_GE(n.hi[c], std::max(l.hi[c], r.hi[c]));
  }
  Check(t, vpls, LightTree::Left(node), seen);
  Check(t, vpls, n.right, seen);
}

TEST(LightTree, EveryVplInExactlyOneLeafWithConsistentBounds) {
  VplSet set = BuiltinVpls(5000);
  LightTree tree(set.vpls);
  ASSERT_NE(tree.finite_root(), LightTree::kNone);
  EXPECT_EQ(tree.infinite_root(), LightTree::kNone);
  EXPECT_EQ(tree.nodes().size(), 2 * set.vpls.size() - 1);
  std::vector<int> seen(set.vpls.size(), 0);
  Check(tree, set.vpls, tree.finite_root(), &seen);
  for (int s : seen) ASSERT_EQ(s, 1);
  for (const Vpl& v : set.vpls) {
    const LightNode& root = tree.nodes()[tree.finite_root()];
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(v.p[c], root.lo[c]);
      EXPECT_LE(v.p[c], root.hi[c]);
    }
  }
}

TEST(LightTree, DeltaEmittersFlagTheirAncestorsWithTheirIntensity) {
  // A floor lit by two point lights, a spot and an area light: every node
  // knows the summed intensity of the delta emitters below it (their pairs
  // are not clamped), and nothing else is flagged; a light-data blob keeps it.
  auto scene = test::LoadXml(test::Scene06("", R"(
  <shape type="rectangle"><transform name="toWorld"><scale value="4"/></transform>
    <bsdf type="diffuse"/></shape>
  <shape type="rectangle"><transform name="toWorld"><scale value="0.3"/><rotate x="1" angle="180"/>
    <translate z="2"/></transform><emitter type="area"><rgb name="radiance" value="4"/></emitter></shape>
  <emitter type="point"><point name="position" x="1" y="0" z="1"/><rgb name="intensity" value="2"/></emitter>
  <emitter type="point"><point name="position" x="-1" y="1" z="0.5"/><rgb name="intensity" value="1,3,1"/></emitter>
  <emitter type="spot"><transform name="toWorld"><lookat origin="0,-1,1" target="0,0,0"/></transform>
    <rgb name="intensity" value="5"/></emitter>)", "0,-3,3", 8, 40));
  VplSet set = TraceVpls(*scene, {.target_vpls = 3000, .seed = 3});
  LightTree tree = BuildLightTree(*scene, set, 1);
  const auto& nodes = tree.nodes();
  // Members' delta intensity, bottom-up (children follow their parent).
  std::vector<Color> delta(nodes.size());
  int delta_leaves = 0;
  for (size_t i = nodes.size(); i-- > 0;) {
    if (nodes[i].leaf) {
      bool is_delta = RoleOf(*scene, set.vpls[nodes[i].rep]) == VplRole::kDeltaEmitter;
      delta[i] = is_delta ? nodes[i].I : Color();
      delta_leaves += is_delta;
    } else {
      delta[i] = delta[LightTree::Left(uint32_t(i))] + delta[nodes[i].right];
    }
  }
  EXPECT_EQ(delta_leaves, 3) << "one VPL per delta light";
  int flagged = 0;
  for (size_t i = 0; i < nodes.size(); ++i) {
    EXPECT_EQ(bool(nodes[i].delta), delta[i].Max() > 0) << "node " << i;
    EXPECT_FLOAT_EQ(tree.DeltaIntensity(uint32_t(i)), delta[i].Max()) << "node " << i;
    flagged += nodes[i].delta;
  }
  EXPECT_GT(flagged, 3);
  EXPECT_LT(flagged, int(nodes.size()) / 10) << "a delta leaf's ancestors only";
  VplSet back;
  LightTree back_tree;
  DeserializeLightData(SerializeLightData(set, tree), &back, &back_tree);
  for (uint32_t i = 0; i < nodes.size(); ++i)
    ASSERT_EQ(back_tree.DeltaIntensity(i), tree.DeltaIntensity(i)) << "node " << i;
}

TEST(LightTree, RepresentativesAreDrawnInProportionToIntensity) {
  // A node over 8 VPLs with very different intensities: over 40000 sets,
  // each VPL is the representative with probability I / I_node.
  std::vector<Vpl> vpls(8);
  for (int i = 0; i < 8; ++i) {
    vpls[i].kind = VplKind::kIsotropic;
    vpls[i].p = Vec3(float(i), 0, 0);
    vpls[i].I = Color(float(1 + i * i));
  }
  LightTree tree(vpls);
  uint32_t root = tree.finite_root();
  std::vector<double> count(8, 0);
  constexpr int kSets = 40000;
  for (uint32_t s = 0; s < kSets; ++s) count[tree.Representative(root, s)]++;
  double total = 0, chi2 = 0;
  for (const Vpl& v : vpls) total += v.I.Luminance();
  for (int i = 0; i < 8; ++i) {
    double e = kSets * vpls[i].I.Luminance() / total;
    chi2 += (count[i] - e) * (count[i] - e) / e;
  }
  EXPECT_GT(test::ChiSquarePValue(chi2, 7), 1e-3) << "chi2 " << chi2;
  // A child's representative is its parent's whenever the descent passes
  // through it.
  const LightNode& r = tree.nodes()[root];
  for (uint32_t s = 0; s < 200; ++s) {
    uint32_t rep = tree.Representative(root, s);
    bool in_left = false;
    std::vector<uint32_t> stack = {LightTree::Left(root)};
    while (!stack.empty()) {
      uint32_t id = stack.back();
      const LightNode& n = tree.nodes()[id];
      stack.pop_back();
      if (n.leaf) in_left |= n.rep == rep;
      else stack.insert(stack.end(), {LightTree::Left(id), n.right});
    }
    EXPECT_EQ(tree.Representative(in_left ? LightTree::Left(root) : r.right, s), rep);
  }
}

TEST(LightTree, ChildRepresentativeAgreesWithTheDescent) {
  VplSet set = BuiltinVpls(2000);
  LightTree tree(set.vpls);
  for (uint32_t s = 0; s < 64; ++s)
    for (uint32_t n = 0; n < tree.nodes().size(); n += 13) {
      const LightNode& node = tree.nodes()[n];
      if (node.leaf) continue;
      uint32_t rep = tree.Representative(n, s);
      for (uint32_t c : {LightTree::Left(n), node.right})
        ASSERT_EQ(tree.ChildRepresentative(n, rep, c, s), tree.Representative(c, s));
    }
}

TEST(LightTree, InfiniteVplsGetTheirOwnSubtree) {
  std::vector<Vpl> vpls(3);
  vpls[0].kind = VplKind::kInfinite;
  vpls[0].n = Vec3(0, 0, 1);
  vpls[0].I = Color(1.f);
  vpls[1] = vpls[0];
  vpls[1].n = Vec3(1, 0, 0);
  vpls[2].kind = VplKind::kIsotropic;
  vpls[2].I = Color(2.f);
  LightTree tree(vpls);
  ASSERT_NE(tree.infinite_root(), LightTree::kNone);
  const LightNode& inf = tree.nodes()[tree.infinite_root()];
  EXPECT_FALSE(inf.leaf);
  EXPECT_TRUE(inf.infinite);
  EXPECT_EQ(inf.I, Color(2.f));
  EXPECT_TRUE(tree.nodes()[tree.finite_root()].leaf);
}

TEST(LightTree, ReorderingPutsSubtreesContiguousAndKeepsRepresentatives) {
  VplSet set = BuiltinVpls(3000);
  LightTree tree(set.vpls);
  std::vector<Vec3> before;
  for (uint32_t n = 0; n < tree.nodes().size(); n += 5)
    for (uint32_t s : {0u, 7u, 63u, 200u}) before.push_back(set.vpls[tree.Representative(n, s)].p);
  tree.ReorderVpls(&set.vpls);
  size_t k = 0;
  for (uint32_t n = 0; n < tree.nodes().size(); n += 5)
    for (uint32_t s : {0u, 7u, 63u, 200u}) ASSERT_EQ(set.vpls[tree.Representative(n, s)].p, before[k++]);
  // Leaves in depth-first order hold VPLs 0, 1, 2, ...
  uint32_t next = 0;
  for (const LightNode& n : tree.nodes()) {
    if (n.leaf) {
      ASSERT_EQ(n.rep, next++);
    }
  }
  EXPECT_EQ(next, set.vpls.size());
  std::vector<int> seen(set.vpls.size(), 0);
  Check(tree, set.vpls, tree.finite_root(), &seen);
  for (int c : seen) ASSERT_EQ(c, 1);
}

}  // namespace
}  // namespace bdlc
