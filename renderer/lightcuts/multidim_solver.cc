#include "renderer/lightcuts/multidim_solver.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "renderer/lightcuts/cluster_bound.h"
#include "renderer/lightcuts/cut_heap.h"
#include "renderer/materials/bsdf.h"

namespace bdlc {
namespace {

// Inlined into every bound (GCC outlines it once it has two callers).
[[gnu::always_inline]] inline float BoxBoxDistance2(const Vec3& alo, const Vec3& ahi, const Vec3& blo,
                                                    const Vec3& bhi) {
  float d2 = 0;
  for (int i = 0; i < 3; ++i) {
    float v = std::max(std::max(blo[i] - ahi[i], alo[i] - bhi[i]), 0.f);
    d2 += v * v;
  }
  return d2;
}

struct Entry {
  uint32_t g, l;    // nodes
  uint32_t gv, lv;  // representative VPS and VPL
  uint32_t salt;    // the light node whose hash chose gv (GatherTree::Representative)
  float bound;
  Color value;      // PairValue(gv, lv): per unit strength and intensity
  Color estimate;   // S_G ⊙ value ⊙ I_L
  bool operator<(const Entry& o) const { return bound < o.bound; }
};

// True when every point of box L lies on or behind the tangent plane of
// every point of box G whose normal is in `normals`: max over n in the cone
// and v in L − G of n·v ≤ 0, bounded by cos θ · max(a·v) + sin θ · max |v|
// (a the cone's axis). Exact for a flat cluster (θ = 0): VPLs on the VPSs'
// own wall or behind it, which the sphere-to-sphere direction cone cannot
// tell apart from VPLs in front. The slack of 1e-5 of the boxes' extent
// covers rounding in the hit points of a shared plane.
bool BehindTangentPlanes(const Vec3& glo, const Vec3& ghi, const Cone& normals, const Vec3& llo,
                         const Vec3& lhi) {
  if (normals.IsSphere() || normals.cos_half <= 0) return false;
  float max_dot = 0, max_len2 = 0;
  for (int i = 0; i < 3; ++i) {
    float lo = llo[i] - ghi[i], hi = lhi[i] - glo[i];  // v's range on this axis
    max_dot += std::max(normals.axis[i] * lo, normals.axis[i] * hi);
    max_len2 += std::max(lo * lo, hi * hi);
  }
  float max_len = std::sqrt(max_len2);
  return normals.cos_half * max_dot + normals.sin_half * max_len <= 1e-5f * max_len;
}

}  // namespace

float PairErrorBound(const std::vector<Vps>& vps, const GatherTree& gather, uint32_t g,
                     const LightTree& lights, uint32_t l, const MultidimSettings& s) {
  const LightNode& L = lights.nodes()[l];
  const GatherNode& G = gather.nodes()[g];
  if (G.leaf && (L.leaf || NarrowAtInfinity(L, s.infinite_leaf_chord2))) return 0;
  float c_clamp = float(s.weights.c_clamp);
  if (L.subsurface) [[unlikely]] {
    if (!s.subsurface || !G.subsurface) return 0;
    float d_min = std::sqrt(BoxBoxDistance2(G.lo, G.hi, L.lo, L.hi));
    float mtd = SubsurfaceTransitBound::kMaterial * s.subsurface->Max(d_min) * L.d_omni;
    return ClampedClusterBound(G.S.Max(), L.I.Max(), 0, mtd, c_clamp);
  }
  // Members that only reflect see nothing of lights behind them.
  if (G.lobed && G.lobeless_count == 0 && !L.infinite &&
      BehindTangentPlanes(G.lo, G.hi, G.normals, L.lo, L.hi))
    return 0;
  Cone c;
  float t_hat;
  if (L.infinite) {
    c = DirectionConeToCluster(Vec3(0), L);
    t_hat = 1;
  } else {
    Vec3 cg = (G.lo + G.hi) * 0.5f, cl = (L.lo + L.hi) * 0.5f;
    float rg = 0.5f * Length(G.hi - G.lo), rl = 0.5f * Length(L.hi - L.lo);
    Vec3 d = cl - cg;
    float dist = Length(d);
    if (dist > rg + rl) {
      c = Cone::FromSine(d / dist, (rg + rl) / dist * 1.0001f + 1e-6f);
    } else {
      c = Cone::Sphere();
    }
    t_hat = 1 / BoxBoxDistance2(G.lo, G.hi, L.lo, L.hi);
  }
  // The clamp often binds (near or overlapping boxes): the costly terms —
  // cube maps and lobeless members — only when they can change the bound.
  float clamped = G.S.Max() * L.I.Max() * c_clamp;
  float delta_i = lights.DeltaIntensity(l);  // pairs the clamp does not bound
  auto binds = [&](float m, float d) {
    return delta_i == 0 && m > 0 && d > 0 && m * t_hat * d >= c_clamp;
  };
  Cone toward = c.Reversed();
  float d_hat = MaxDirectionality(L, nullptr, toward);
  float m_hat = MaxLobeMaterialOverCone(G, c);
  if (binds(m_hat, d_hat)) return clamped;
  if (const CubeMapBound* map = lights.MapOf(l)) d_hat += map->MaxOver(toward);
  if (d_hat == 0) return 0;
  if (binds(m_hat, d_hat)) return clamped;
  if (G.map != GatherNode::kNoMap) {
    m_hat = std::max(m_hat, gather.maps()[G.map].MaxOver(c));
  } else {
    const auto& lobeless = gather.lobeless();
    for (uint32_t k = G.lobeless_first; k < G.lobeless_first + G.lobeless_count; ++k) {
      m_hat = std::max(m_hat, MaxMaterialOverCone(vps[lobeless[k]], c));
      if (!(m_hat < kInfinity)) break;
    }
  }
  float mtd = m_hat * t_hat * d_hat;
  if (std::isnan(mtd)) mtd = kInfinity;
  return ClampedClusterBound(G.S.Max(), L.I.Max(), delta_i, mtd, c_clamp);
}

Color SolveMultidimensional(const Scene& scene, const VplSet& vpls, const LightTree& lights,
                            const std::vector<Vps>& vps, const std::vector<uint32_t>& eye,
                            const GatherTree& gather, const MultidimSettings& s,
                            LightcutStats* stats) {
  const auto& gn = gather.nodes();
  const auto& ln = lights.nodes();
  auto set_of = [&](uint32_t gv) { return eye[gv] % uint32_t(s.representatives); };
  auto make = [&](uint32_t g, uint32_t l, uint32_t gv, uint32_t lv, uint32_t salt,
                  const Color* known) {
    // A VPS's pair with a narrow cluster at infinity is final (PairErrorBound
    // 0): its VPL comes from the (pixel, eye path)'s own set.
    if (gn[g].leaf && NarrowAtInfinity(ln[l], s.infinite_leaf_chord2)) {
      uint32_t own = lights.Representative(l, NarrowSet(s.pixel_salt, eye[gv]));
      if (own != lv) known = nullptr;
      lv = own;
    }
    Color value = known ? *known : PairValue(scene, vps[gv], vpls.vpls[lv], s.weights, stats);
    return Entry{g, l, gv, lv, salt, PairErrorBound(vps, gather, g, lights, l, s), value,
                 gn[g].S * value * ln[l].I};
  };
  CutHeap<Entry> queue;
  Color total;
  uint32_t g0 = gather.root();
  for (uint32_t root : lights.roots()) {
    if (root == LightTree::kNone) continue;
    uint32_t gv0 = gather.Representative(g0, root);
    Entry e = make(g0, root, gv0, lights.Representative(root, set_of(gv0)), root, nullptr);
    total += e.estimate;
    queue.Push(e);
  }
  float floor = s.floor * gn[g0].S.Max();
  uint64_t cut = queue.size();
  while (!queue.empty()) {
    const Entry& top = queue.top();
    if (top.bound <= s.error * std::max(total.Max(), floor) || int(cut) >= s.max_cut) break;
    Entry e = top;  // replaced by its first child below
    total -= e.estimate;
    const GatherNode& G = gn[e.g];
    const LightNode& L = ln[e.l];
    // Split the side whose cluster is larger (the other one when it is a leaf).
    bool split_light;
    if (G.leaf) split_light = true;
    else if (L.leaf || NarrowAtInfinity(L, s.infinite_leaf_chord2)) split_light = false;
    else if (L.infinite) split_light = true;
    else split_light = LengthSquared(L.hi - L.lo) >= LengthSquared(G.hi - G.lo);
    // The two children as (gather, light, VPS, VPL, salt); `keep`: the pair
    // and its evaluation are the parent's.
    struct Child {
      uint32_t g, l, gv, lv, salt;
      bool keep;
    } kids[2];
    if (split_light) {
      // The child holding the representative VPL keeps the pair; the other
      // draws a VPS of its own, salted by itself, so that sibling clusters
      // do not share one VPS's error.
      uint32_t ids[2] = {LightTree::Left(e.l), L.right};
      uint32_t chosen = lights.ChosenChild(e.l, set_of(e.gv));
      for (int k = 0; k < 2; ++k) {
        if (ids[k] == chosen) {
          kids[k] = {e.g, ids[k], e.gv, e.lv, e.salt, true};
          continue;
        }
        uint32_t gv = gather.Representative(e.g, ids[k]);
        uint32_t lv = lights.Representative(ids[k], set_of(gv));
        kids[k] = {e.g, ids[k], gv, lv, ids[k], false};
      }
    } else {
      // The child holding the representative VPS keeps the pair: the
      // descent with the same salt that chose it passes through that child.
      // The other descends for its own.
      uint32_t ids[2] = {G.left, G.right};
      uint32_t holder = gather.ChildHolding(e.g, e.gv);
      for (int k = 0; k < 2; ++k) {
        if (ids[k] == holder) {
          kids[k] = {ids[k], e.l, e.gv, e.lv, e.salt, true};
          continue;
        }
        uint32_t gv = gather.Representative(ids[k], e.salt);
        kids[k] = {ids[k], e.l, gv, lights.Representative(e.l, set_of(gv)), e.salt, false};
      }
    }
    // Start the memory reads of the new pairs, then bound the kept child
    // while they arrive: at 10^6 VPLs a VPL record is a cache miss.
    for (const Child& k : kids) {
      if (k.keep) continue;
      __builtin_prefetch(&vpls.vpls[k.lv]);
      __builtin_prefetch(&ln[k.l]);
    }
    bool replaced = false;
    for (bool kept : {true, false}) {
      for (const Child& k : kids) {
        if (k.keep != kept) continue;
        Entry c = make(k.g, k.l, k.gv, k.lv, k.salt, k.keep ? &e.value : nullptr);
        total += c.estimate;
        if (replaced) queue.Push(c);
        else queue.ReplaceTop(c);
        replaced = true;
      }
    }
    ++cut;
  }
  stats->cut_size += cut;
  return total;
}

}  // namespace bdlc
