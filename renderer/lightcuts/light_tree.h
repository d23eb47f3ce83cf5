// The light tree: a binary tree over all VPLs of a frame, built once in
// pass 1 and shared by every pixel (Walter et al. 2005, 2006, 2012 §5).
//
// Plain data: nodes in one array, children by index, one VPL per leaf, so
// the tree serialises with the VPLs into the frame's shared blob. Finite
// VPLs and VPLs at infinity live in separate subtrees (their bounds differ:
// no distance term at infinity).
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/core/vec.h"
#include "renderer/vpl/vpl.h"

namespace bdlc {

struct LightNode {
  // Finite clusters: bounding box of positions. Clusters at infinity:
  // bounding box of the unit directions toward the lights.
  Vec3 lo, hi;
  Color I;              // summed intensity of the cluster
  uint32_t left = 0;    // children (inner nodes)
  uint32_t right = 0;
  uint32_t vpl = 0;     // leaves: the VPL
  uint32_t rep = 0;     // representative VPL of set 0 (see Representative)
  uint32_t count = 0;   // VPLs below
  uint8_t leaf = 0;
  uint8_t infinite = 0;
};

class LightTree {
 public:
  LightTree() = default;
  // O(n log n): top-down median splits on the widest of position (scaled to
  // the scene) and, for oriented VPLs, normal direction.
  explicit LightTree(const std::vector<Vpl>& vpls);

  const std::vector<LightNode>& nodes() const { return nodes_; }
  // Root of the finite subtree and of the subtree at infinity; kNone if empty.
  static constexpr uint32_t kNone = 0xffffffffu;
  uint32_t finite_root() const { return finite_root_; }
  uint32_t infinite_root() const { return infinite_root_; }
  size_t bytes() const { return nodes_.size() * sizeof(LightNode); }

  // Representative VPL `set` of a node: a descent that picks each child in
  // proportion to its intensity with a hash of (node, set). Distributed as
  // the intensities; a child's representative equals its parent's whenever
  // the parent's descent passes through it; set 0 is stored (rep).
  uint32_t Representative(uint32_t node, uint32_t set) const;

  // For deserialisation: adopts nodes and roots as they were serialised.
  static LightTree FromNodes(std::vector<LightNode> nodes, uint32_t finite_root,
                             uint32_t infinite_root);

 private:
  uint32_t Build(const std::vector<Vpl>& vpls, uint32_t* idx, uint32_t n, bool infinite,
                 float direction_scale);

  std::vector<LightNode> nodes_;
  uint32_t finite_root_ = kNone, infinite_root_ = kNone;
};

}  // namespace bdlc
