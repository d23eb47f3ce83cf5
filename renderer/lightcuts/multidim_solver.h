// Multidimensional lightcuts (Walter et al. 2006) with the weights of
// Walter et al. 2012: one cut through (gather tree × light tree) per pixel.
// A cut entry is a (gather cluster, light cluster) pair estimated from one
// representative VPS–VPL pair; the entry with the largest error bound is
// refined — on the side with the larger box — until every bound is below
// `error` × the pixel's estimate, or the cut holds `max_cut` pairs.
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/lightcuts/gather_tree.h"
#include "renderer/lightcuts/light_tree.h"
#include "renderer/lightcuts/lightcut_solver.h"

namespace bdlc {

struct MultidimSettings {
  float error = 0.02f;
  int max_cut = 20000;
  WeightSettings weights;   // C_clamp, C_D (must match the tree's), ...
  float floor = 0;          // in radiance: estimates are compared with max(estimate, floor · S)
  int representatives = 64; // light representative set = eye path of the VPS mod this
  // As LightcutSettings::infinite_leaf_chord2: a pair of a VPS and such a
  // cluster is not refined (the gather side still is, down to each VPS).
  float infinite_leaf_chord2 = 0;
  uint64_t pixel_salt = 0;  // NarrowSet's: the pixel's
  // The scene's subsurface terms (null: it has no subsurface material).
  const SubsurfaceTransitBound* subsurface = nullptr;
};

// `eye` holds each VPS's eye path index (it picks the light representative set).
Color SolveMultidimensional(const Scene& scene, const VplSet& vpls, const LightTree& lights,
                            const std::vector<Vps>& vps, const std::vector<uint32_t>& eye,
                            const GatherTree& gather, const MultidimSettings& settings,
                            LightcutStats* stats);

// Bound of the pair (gather node, light node): S_G I_L min(C_clamp, M̂ T̂ D̂),
// with M̂ the largest material bound of the gather cluster's VPSs over the
// cone of directions between the two boxes. 0 when both are leaves (a
// narrow cluster at infinity counting as one).
float PairErrorBound(const std::vector<Vps>& vps, const GatherTree& gather, uint32_t g,
                     const LightTree& lights, uint32_t l, const MultidimSettings& settings);

}  // namespace bdlc
