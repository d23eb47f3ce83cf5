#include "renderer/lightcuts/lightcut_solver.h"

#include <algorithm>
#include <vector>

#include "renderer/lightcuts/cluster_bound.h"
#include "renderer/lightcuts/cut_heap.h"
#include "renderer/lightcuts/gather_tree.h"
#include "renderer/materials/bsdf.h"

namespace bdlc {
namespace {

struct Entry {
  uint32_t node;
  uint32_t rep;
  float bound;
  Color value;     // PairValue of the representative, per unit intensity
  Color estimate;  // value × node intensity
  bool operator<(const Entry& o) const { return bound < o.bound; }
};

}  // namespace

Color PairValue(const Scene& scene, const Vps& vps, const Vpl& vpl, const WeightSettings& weights,
                LightcutStats* stats) {
  ++stats->pairs;
  PairTerms t = EvaluatePair(scene, vps, vpl);
  if (!t.valid) return {};
  Color mtd = t.M * t.D * t.T;
  float w = float(PairWeight(scene, vps, vpl, t, weights));
  if (!(w > 0)) return {};
  if (t.subsurface) [[unlikely]] return mtd * w;  // no visibility under the surface
  if (!scene.has_media()) {
    ++stats->shadow_rays;
    if (scene.Occluded(t.shadow)) return {};
    return mtd * w;
  }
  RenderCounters c;
  Color tr = PairTransmittance(scene, vps, vpl, t, &c);
  stats->shadow_rays += c.shadow_rays;
  stats->medium_inconsistencies += c.medium_inconsistencies;
  return mtd * tr * w;
}

float NodeErrorBound(const Vps& vps, const LightTree& tree, uint32_t node,
                     const LightcutSettings& s) {
  const LightNode& n = tree.nodes()[node];
  if (n.leaf || NarrowAtInfinity(n, s.infinite_leaf_chord2)) return 0;
  const SurfaceHit& x = vps.hit;
  float c_clamp = float(s.weights.c_clamp);
  if (n.subsurface) [[unlikely]] {
    if (!s.subsurface || !IsSubsurfaceEntry(vps)) return 0;
    float mtd = SubsurfaceTransitBound::kMaterial * s.subsurface->Max(std::sqrt(MinDistance2(x.p, n))) * n.d_omni;
    return ClampedClusterBound(vps.S.Max(), n.I.Max(), 0, mtd, c_clamp);
  }
  Cone c = DirectionConeToCluster(x.p, n);
  // τ̂ = 1 through media (MEDIA.md §4).
  float t_hat = n.infinite ? 1.f : 1.f / MinDistance2(x.p, n);
  Cone toward = c.Reversed();
  float d_hat = MaxDirectionality(n, nullptr, toward);
  float m_hat = MaxMaterialOverCone(vps, c);
  float delta_i = tree.DeltaIntensity(node);
  // The cube map only when the clamp does not bind already.
  if (delta_i > 0 || !(m_hat > 0 && d_hat > 0 && m_hat * t_hat * d_hat >= c_clamp)) {
    if (const CubeMapBound* map = tree.MapOf(node)) d_hat += map->MaxOver(toward);
  }
  if (d_hat == 0) return 0;
  float mtd = m_hat * t_hat * d_hat;
  if (std::isnan(mtd)) mtd = kInfinity;  // 0 · ∞: no bound
  return ClampedClusterBound(vps.S.Max(), n.I.Max(), delta_i, mtd, c_clamp);
}

Color SolveLightcut(const Scene& scene, const VplSet& vpls, const LightTree& tree, const Vps& vps,
                    const LightcutSettings& s, LightcutStats* stats) {
  const auto& nodes = tree.nodes();
  float s_max = vps.S.Max();

  auto make = [&](uint32_t node, uint32_t rep, const Color* known_value) {
    const LightNode& n = nodes[node];
    if (NarrowAtInfinity(n, s.infinite_leaf_chord2)) {
      uint32_t own = tree.Representative(node, s.narrow_set);
      if (own != rep) known_value = nullptr;
      rep = own;
    }
    Color value = known_value ? *known_value
                              : PairValue(scene, vps, vpls.vpls[rep], s.weights, stats);
    // Lightcuts' cluster estimate: the representative's terms, the cluster's intensity.
    return Entry{node, rep, NodeErrorBound(vps, tree, node, s), value, value * n.I};
  };

  CutHeap<Entry> queue;
  Color total;
  for (uint32_t root : tree.roots()) {
    if (root == LightTree::kNone) continue;
    Entry e = make(root, tree.Representative(root, s.representative_set), nullptr);
    total += e.estimate;
    queue.Push(e);
  }
  uint64_t cut = queue.size();
  float floor = s.floor * s_max;
  while (!queue.empty()) {
    const Entry& top = queue.top();
    // Refine the cluster with the largest error bound until all are small.
    if (top.bound <= s.error * std::max(total.Max() * s_max, floor) || int(cut) >= s.max_cut) break;
    Entry e = top;  // replaced by its left child below
    total -= e.estimate;
    const LightNode& n = nodes[e.node];
    for (uint32_t child : {LightTree::Left(e.node), n.right}) {
      uint32_t rep = tree.ChildRepresentative(e.node, e.rep, child, s.representative_set);
      // The child holding the parent's representative reuses its evaluation.
      Entry c = make(child, rep, rep == e.rep ? &e.value : nullptr);
      total += c.estimate;
      if (child == LightTree::Left(e.node)) queue.ReplaceTop(c);
      else queue.Push(c);
    }
    ++cut;
  }
  stats->cut_size += cut;
  return total * vps.S;
}

}  // namespace bdlc
