// Upper bounds of a light cluster's contribution to one sensor point:
// the cone of directions between them, the distance, the directionality.
#pragma once

#include <algorithm>

#include "renderer/lightcuts/light_tree.h"
#include "renderer/materials/cone_bound.h"
#include "renderer/scene/scene.h"
#include "renderer/subsurface/diffusion_profile.h"
#include "renderer/vpl/vpl_terms.h"

namespace bdlc {

// Cone of directions from `x` toward the points of the node's box (finite
// clusters) or the node's directions (clusters at infinity). Half angle π
// when x is inside the box.
Cone DirectionConeToCluster(const Vec3& x, const LightNode& node);

// Squared distance from x to the node's box (0 inside). Finite nodes only.
float MinDistance2(const Vec3& x, const LightNode& node);

// Bound of min(D, C_D) over the directions of `toward_x` (unit directions
// leaving the cluster toward the sensor point), from the node's terms.
// `map`: the node's cube map (LightTree::MapOf), if it has one.
float MaxDirectionality(const LightNode& node, const CubeMapBound* map, const Cone& toward_x);

// Bound of S Σ_k I_k w_k M_k T_k D_k over a cluster's VPLs from `mtd` ≥
// every pair's M T D (S, I: their largest channels): w^C caps each pair
// at C_clamp but a delta emitter's (VplRole), whose share of the
// intensity's largest channel `delta_i` bounds (LightTree::DeltaIntensity).
inline float ClampedClusterBound(float s_max, float i_max, float delta_i, float mtd, float c_clamp) {
  float b = s_max * i_max * std::min(c_clamp, mtd);
  if (delta_i > 0 && mtd > c_clamp) b += s_max * delta_i * (mtd - c_clamp);
  return b;
}

// The subsurface segments' terms over clusters (ALGORITHM.md §6: T̂ =
// π g(d_min)), for every subsurface material of a scene: a pair of a VPS at
// an entry (IsSubsurfaceEntry) and a kSubsurfaceEntry VPL has T ≤
// Max(d_min) (g decreases with r), D ≤ 1 and M ≤ 1/π (M = EndWeight /
// (π max EndWeight)). A VPS that is no entry has no such pair, nor an
// entry VPS any other.
class SubsurfaceTransitBound {
 public:
  explicit SubsurfaceTransitBound(const Scene& scene);
  bool empty() const { return profiles_.empty(); }
  // max over materials and channels of π g(d).
  float Max(float d_min) const;
  static constexpr float kMaterial = 1.0001f * kInvPi;

 private:
  std::vector<DiffusionProfile> profiles_;
};

}  // namespace bdlc
