// The light tree: a binary tree over all VPLs of a frame, built once in
// pass 1 and shared by every pixel (Walter et al. 2005, 2006, 2012 §5).
//
// Plain data: nodes in one array, children by index, one VPL per leaf, so
// the tree serialises with the VPLs into the frame's shared blob. Finite
// VPLs, VPLs at infinity and VPLs where light entered a subsurface material
// live in separate subtrees (their bounds differ: no distance term at
// infinity; subsurface segments only, with T = π g(d)).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "renderer/core/rng.h"
#include "renderer/core/vec.h"
#include "renderer/lightcuts/cube_map_bound.h"
#include "renderer/materials/cone_bound.h"
#include "renderer/vpl/vpl.h"

namespace bdlc {

struct LightNode {
  // Finite clusters: bounding box of positions. Clusters at infinity:
  // bounding box of the unit directions toward the lights.
  Vec3 lo, hi;
  Color I;              // summed intensity of the cluster
  // Directionality bound of the members (min(D, C_D) with the diffuse-VPL
  // constraint folded in), toward a direction ω leaving the cluster:
  //   D̂(ω) ≤ d_cos · max cos(ω, normal cone) + d_hemi · [ω above the cone] + d_omni.
  // The normal cone bounds the geometric normals of oriented members
  // (meaningless when `oriented` is 0: there are none).
  Cone cone;
  float d_cos = 0, d_hemi = 0, d_omni = 0;
  uint32_t right = 0;   // the right child (inner nodes); the left one is the next node
  uint32_t rep = 0;     // representative VPL of set 0 (see Representative); leaves: their VPL
  uint8_t leaf : 1 = 0;
  uint8_t infinite : 1 = 0;
  uint8_t oriented : 1 = 0;
  // Many glossy members: min(D, C_D) of all of them is bounded by a cube map
  // (LightTree::MapOf), and d_hemi leaves them out.
  uint8_t mapped : 1 = 0;
  // Holds a delta emitter's VPL, whose pairs are not clamped (VplRole): its
  // share of I is LightTree::DeltaIntensity.
  uint8_t delta : 1 = 0;
  // In the subtree of kSubsurfaceEntry VPLs: pairs only with VPSs where eye
  // paths enter the same shape (cluster_bound.h: SubsurfaceTransitBound).
  uint8_t subsurface : 1 = 0;
  // Row of the node in the representative table (upper levels only), or
  // kNoSlot. Not serialised: rebuilt from the nodes.
  uint16_t slot = 0xffff;
};

// A cluster at infinity (not a leaf) whose members' directions all lie
// within the angle of chord sqrt(chord2) of each other: its direction box's
// diagonal, which bounds every member-to-member chord, is at most that.
// chord2 = 0: none is.
inline bool NarrowAtInfinity(const LightNode& n, float chord2) {
  return chord2 > 0 && n.infinite && !n.leaf && LengthSquared(n.hi - n.lo) <= chord2;
}
// The representative set that estimates such a cluster for one eye path of
// one pixel: its own for every (pixel, eye path), so the representatives'
// error is noise that averages over eye paths and pixels. The shared sets
// (eye path mod 64) would be one coherent error across the whole image,
// which no bound limits here.
inline uint32_t NarrowSet(uint64_t pixel_salt, uint32_t eye) {
  return 64 + uint32_t(Mix64(pixel_salt ^ (uint64_t(eye) << 40)) >> 33);
}

class LightTree {
 public:
  // For a set of glossy VPLs, the upper bound of min(D, C_D) over a cone of
  // outward directions of all of them (VplDirectionalityBound): made once
  // per set, evaluated on each cell of the set's cube map.
  using GlossyBound = std::function<CubeMapBound::ConeBound(const std::vector<uint32_t>& vpls)>;
  // Clusters of at least this many glossy VPLs (by default) bound them by a
  // cube map of at most kMapCells cells; smaller ones by C_D.
  static constexpr uint32_t kMapMembers = 64;
  static constexpr int kMapCells = 128;

  LightTree() = default;
  // O(n log n): top-down median splits on the widest of position (scaled to
  // the scene) and, for oriented VPLs, normal direction.
  // `c_d` is the diffuse-VPL constant C_D (infinity: no constraint), and
  // `glossy` tells, per VPL, that its D is not bounded by d_cos · cos
  // (from its BSDF); null when every surface VPL is diffuse.
  // With `glossy_bound`, clusters of many glossy VPLs get cube maps.
  // `delta` marks, per VPL, the VPLs of delta emitters (null: none is).
  explicit LightTree(const std::vector<Vpl>& vpls, float c_d = 1,
                     const std::vector<uint8_t>* glossy = nullptr,
                     const GlossyBound& glossy_bound = {}, uint32_t map_members = kMapMembers,
                     const std::vector<uint8_t>* delta = nullptr);

  const std::vector<LightNode>& nodes() const { return nodes_; }
  // Nodes are laid out depth first: a left child follows its parent.
  static uint32_t Left(uint32_t node) { return node + 1; }
  // Root of the finite subtree, of the subtree at infinity and of the
  // subsurface entries'; kNone if empty.
  static constexpr uint32_t kNone = 0xffffffffu;
  uint32_t finite_root() const { return finite_root_; }
  uint32_t infinite_root() const { return infinite_root_; }
  uint32_t subsurface_root() const { return subsurface_root_; }
  std::array<uint32_t, 3> roots() const { return {finite_root_, infinite_root_, subsurface_root_}; }
  size_t bytes() const;
  // The cube map of a mapped node, else null.
  const CubeMapBound* MapOf(uint32_t node) const;
  // The largest channel of the summed intensity of the delta emitters' VPLs
  // in the cluster: 0 unless the node's `delta` flag is set. Few nodes have
  // it (a delta light's leaf and its ancestors), so a sorted list holds them.
  float DeltaIntensity(uint32_t node) const {
    return nodes_[node].delta ? FlaggedDeltaIntensity(node) : 0.f;
  }
  // Mapped nodes in increasing order, and their maps.
  const std::vector<uint32_t>& mapped_nodes() const { return mapped_; }
  const std::vector<CubeMapBound>& maps() const { return maps_; }
  // Representative sets tabulated for the upper levels (where descents are
  // longest); the rest are descended on demand.
  static constexpr uint32_t kTabulatedSets = 64;

  // Representative VPL `set` of a node: a descent that picks each child in
  // proportion to its intensity with a hash of (node, set). Distributed as
  // the intensities; a child's representative equals its parent's whenever
  // the parent's descent passes through it; set 0 is stored (rep).
  uint32_t Representative(uint32_t node, uint32_t set) const;
  // The same for `child` of `parent`, knowing the parent's: the parent's
  // descent passes through one child, which shares its representative; only
  // the other child needs a descent.
  uint32_t ChildRepresentative(uint32_t parent, uint32_t parent_rep, uint32_t child,
                               uint32_t set) const;
  // The child of an inner node that its descent for `set` passes through:
  // the one whose representative `set` is the parent's.
  uint32_t ChosenChild(uint32_t parent, uint32_t set) const {
    const DescentStep& d = descent_[parent];
    return Step(parent, d, set);
  }

  // Reorders `vpls` (the ones the tree was built from) into leaf order and
  // renumbers the tree to match: every subtree's VPLs become contiguous,
  // so the representatives a cut evaluates share cache lines.
  void ReorderVpls(std::vector<Vpl>* vpls);

  // For deserialisation: adopts nodes and roots as they were serialised.
  static LightTree FromNodes(std::vector<LightNode> nodes, uint32_t finite_root,
                             uint32_t infinite_root, uint32_t subsurface_root = kNone,
                             std::vector<uint32_t> mapped = {},
                             std::vector<CubeMapBound> maps = {});

 private:
  struct BuildItem {
    float key[6];
    uint32_t vpl;
  };
  uint32_t Build(const std::vector<Vpl>& vpls, BuildItem* items, uint32_t n, bool infinite);
  void SetLeafBounds(LightNode* node, const Vpl& v, uint8_t glossy) const;
  void BuildMaps(const GlossyBound& bound, uint32_t map_members);
  // Flags the ancestors of the delta leaves and sums their intensities.
  void BuildDeltaIntensities();
  float FlaggedDeltaIntensity(uint32_t node) const;
  uint32_t Descend(uint32_t node, uint32_t set) const;
  // Tabulates the representatives of the nodes above depth 0.7 log2(n), so the
  // table stays a small fraction of the tree at any size.
  void BuildRepresentativeTable();

  // What a representative descent reads, 8 bytes per node so that a descent
  // touches one cache line per few levels: the right child (the left one is
  // the next node) and the probability of going left; leaves: the VPL, and
  // p_left < 0. Rebuilt from the nodes, not serialised.
  struct DescentStep {
    uint32_t right;
    float p_left;
  };
  void BuildDescentSteps();
  // The uniform number of (node, set) that a descent compares with p_left.
  // A full mix: the left child is node + 1, and a multiplicative hash of
  // consecutive ids correlates a parent's and a child's choices, which
  // skews the representatives away from ∝ intensity.
  static float HashToUnit(uint32_t node, uint32_t set) {
    return float(Mix64((uint64_t(node) << 32) | set) >> 40) * 0x1p-24f;
  }
  // The child a descent takes, without a branch to mispredict.
  static uint32_t Step(uint32_t node, const DescentStep& d, uint32_t set) {
    uint32_t left = 0u - uint32_t(HashToUnit(node, set) < d.p_left);  // all ones: left
    return (Left(node) & left) | (d.right & ~left);
  }

  std::vector<DescentStep> descent_;
  std::vector<uint32_t> table_;  // slot × kTabulatedSets
  std::vector<uint32_t> mapped_;
  std::vector<CubeMapBound> maps_;
  std::vector<std::pair<uint32_t, float>> delta_i_;  // (node, DeltaIntensity), by node
  // Build inputs, valid during construction only.
  float c_d_ = 1;
  const std::vector<uint8_t>* glossy_ = nullptr;
  const std::vector<uint8_t>* delta_ = nullptr;

  std::vector<LightNode> nodes_;
  uint32_t finite_root_ = kNone, infinite_root_ = kNone, subsurface_root_ = kNone;
};

}  // namespace bdlc
