// The gather tree: a binary tree over one pixel's VPSs (Walter et al. 2006),
// built per pixel, so that multidimensional lightcuts can treat groups of
// sensor points as one cluster.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "renderer/lightcuts/cube_map_bound.h"
#include "renderer/vpl/vpl_terms.h"

namespace bdlc {

struct GatherNode {
  Vec3 lo, hi;        // bounding box of the VPS positions
  Color S;            // summed strength
  // Material bound M̂(ψ) of the members, with what is known of their weights
  // folded in (VpsWeightState::FoldMaterialBound): each member's bound is
  // scaled by its P_{j−1}, and M̂ ≤ `m_cap`, the largest P_{j−1} Γ_j (∞ while
  // some member has Γ_j = ∞, as every first VPS of an eye path). Those whose BSDF has a lobe bound
  // (Bsdf::BoundingLobe) contribute m_cos · max(0, cos(ψ, n)) for a normal n
  // in `normals` plus, per lobe shape, peak · LobeFalloff(shape, rate,
  // tan²(δ/2)), δ the angle from ψ to an axis in that shape's cone (O(1) per
  // bound, exact for Lambertian); the others ("lobeless": transmitting
  // lobes) are bounded one by one:
  // GatherTree::lobeless()[lobeless_first, lobeless_first + lobeless_count),
  // or, for clusters of many, by a cube map: GatherTree::maps()[map].
  // The wo-side shading normals of every member with a lobe bound (all of
  // them reflect only: M = 0 below their tangent planes).
  Cone normals;
  float m_cos = 0;    // 0: no cosine lobe
  float m_cap = kInfinity;
  struct Lobes {
    Cone axes;
    float peak = 0, rate = 0;  // peak 0: no member has a lobe of this shape
  } lobes[kLobeShapes];
  uint32_t lobeless_first = 0, lobeless_count = 0;
  uint32_t map = kNoMap;
  static constexpr uint32_t kNoMap = 0xffffffffu;
  uint32_t left = 0, right = 0;
  uint32_t rep = 0;   // leaves: their VPS
  uint32_t first = 0, count = 0;  // the VPSs below: order[first, first + count)
  uint8_t leaf = 0;
  uint8_t lobed = 0;  // some member has a lobe bound (`normals` is set)
  uint8_t subsurface = 0;  // some member is a subsurface entry (IsSubsurfaceEntry)
};

// Whether the VPS is where an eye path entered a subsurface material: its
// pairs are subsurface segments to kSubsurfaceEntry VPLs.
inline bool IsSubsurfaceEntry(const Vps& v) { return !v.InMedium() && AsSubsurface(v.hit.bsdf); }

// Upper bound of a VPS's M over the directions of a world-space cone, its
// weight folded in.
float MaxMaterialOverCone(const Vps& v, const Cone& world);

// Upper bound of M over a world-space cone for the members with a lobe
// bound: the smallest angles from the cone to the normals and to the lobe
// axes, each in O(1).
inline float MaxLobeMaterialOverCone(const GatherNode& g, const Cone& c) {
  float m = g.m_cos > 0 ? g.m_cos * MaxCosTo(g.normals.Widened(c), c.axis) : 0.f;
  for (int s = 0; s < kLobeShapes; ++s) {
    const GatherNode::Lobes& l = g.lobes[s];
    if (l.peak > 0)
      m += l.peak * LobeFalloff(LobeShape(s), l.rate, MinAngleHalfTan2(l.axes.Widened(c), c.axis));
  }
  return std::min(m, g.m_cap);
}

class GatherTree {
 public:
  // Clusters of at least this many lobeless VPSs bound them by a cube map of
  // at most kMapCells cells (one bound costs a map lookup instead of one
  // BSDF bound per member).
  static constexpr uint32_t kMapMembers = 16;
  static constexpr int kMapCells = 256;

  // `seed` makes the representative choice deterministic per pixel.
  GatherTree(const std::vector<Vps>& vps, uint64_t seed);

  const std::vector<GatherNode>& nodes() const { return nodes_; }
  // VPS indices in tree order: node n covers order()[first, first + count).
  const std::vector<uint32_t>& order() const { return order_; }
  // The child of inner node `node` that holds VPS `vps` (one of its members).
  uint32_t ChildHolding(uint32_t node, uint32_t vps) const {
    const GatherNode& left = nodes_[nodes_[node].left];
    return position_[vps] < left.first + left.count ? nodes_[node].left : nodes_[node].right;
  }
  // The VPSs without a lobe bound, in tree order.
  const std::vector<uint32_t>& lobeless() const { return lobeless_; }
  const std::vector<CubeMapBound>& maps() const { return maps_; }
  uint32_t root() const { return 0; }

  // A representative VPS of `node` for pairing with the light cluster
  // `salt`: drawn in proportion to strength with a hash of (pixel seed,
  // node, salt). One fixed representative per gather cluster would make its
  // error the same for every light cluster it meets, and many small errors
  // of one sign add up; per-pair representatives make them independent.
  uint32_t Representative(uint32_t node, uint32_t salt) const;

 private:
  uint32_t Build(const std::vector<Vps>& vps, uint32_t first, uint32_t count);
  void BuildMaps(const std::vector<Vps>& vps);

  std::vector<GatherNode> nodes_;
  std::vector<uint64_t> key_;  // per node: HashCombine(pixel seed, node)
  // Luminance of strength summed in tree order: a node's VPSs are a range,
  // so a draw ∝ strength is one hash and a binary search of ≤ log2(n) steps.
  std::vector<float> cdf_;
  std::vector<uint32_t> order_;
  std::vector<uint32_t> position_;  // inverse of order_
  std::vector<uint32_t> lobeless_;
  std::vector<CubeMapBound> maps_;
  // Per VPS, during the build: its lobe bound in M units (world axis), if any.
  std::vector<std::optional<LobeBound>> lobe_;
};

}  // namespace bdlc
