// The lightcut of one sensor point (Walter et al. 2005, with the weights of
// Walter et al. 2012): a cut through the light tree whose clusters each
// contribute representative × intensity, refined in order of decreasing
// error bound until every bound is below `error` × the estimate, or the cut
// reaches `max_cut` clusters.
//
// This is the one-dimensional form (one VPS against the light tree); the
// multidimensional form pairs it with a gather tree over a pixel's VPSs.
#pragma once

#include <cstdint>

#include "renderer/lightcuts/cluster_bound.h"
#include "renderer/lightcuts/light_tree.h"
#include "renderer/scene/scene.h"
#include "renderer/vpl/vpl_terms.h"

namespace bdlc {

struct LightcutSettings {
  float error = 0.02f;
  int max_cut = 20000;
  WeightSettings weights;     // C_clamp, C_D (must match the tree's), ...
  uint32_t representative_set = 0;
  // Estimates are compared with max(estimate, floor × S): a dark or occluded
  // point does not refine to the maximum cut. In radiance units.
  float floor = 0;
  // Clusters at infinity narrower than this (NarrowAtInfinity's chord²)
  // are not refined: their representative estimates them, without a bound.
  // Our extension (render_settings.h: infinite_leaf); 0: off, as the paper.
  float infinite_leaf_chord2 = 0;
  uint32_t narrow_set = 0;  // NarrowSet of this VPS's pixel and eye path
  // The scene's subsurface terms (null: it has no subsurface material).
  const SubsurfaceTransitBound* subsurface = nullptr;
};

struct LightcutStats {
  uint64_t cut_size = 0;
  uint64_t pairs = 0;        // representative pairs evaluated
  uint64_t shadow_rays = 0;
  uint64_t medium_inconsistencies = 0;  // RenderCounters'
};

Color SolveLightcut(const Scene& scene, const VplSet& vpls, const LightTree& tree, const Vps& vps,
                    const LightcutSettings& settings, LightcutStats* stats);

// Upper bound of the node's weighted contribution S Σ w M T D I over its
// VPLs (visibility bounded by 1): S I min(C_clamp, M̂ T̂ D̂). 0 for leaves,
// which are evaluated exactly.
float NodeErrorBound(const Vps& vps, const LightTree& tree, uint32_t node,
                     const LightcutSettings& settings);

// The weighted, visible contribution of one pair per unit VPL intensity:
// M T D V w (Color), with w the pair's technique weight (PairWeight).
Color PairValue(const Scene& scene, const Vps& vps, const Vpl& vpl, const WeightSettings& weights,
                LightcutStats* stats);

}  // namespace bdlc
