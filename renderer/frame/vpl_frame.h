// What a frame of VPL rendering shares across all pixels (and, later, all
// workers): the VPLs, their light tree, and the clamping constant.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "renderer/lightcuts/light_tree.h"
#include "renderer/scene/scene.h"
#include "renderer/vpl/vpl.h"
#include "renderer/vpl/vpl_pass.h"

namespace bdlc {

struct VplFrameSettings {
  uint64_t vpls = 1000000;
  uint64_t seed = 0;
  int max_depth = -1;
  float c_d = 1;                    // diffuse-VPL constant (infinity: off)
  std::optional<float> clamp;       // C_clamp; unset: L_a / (800 I_avg)
  std::optional<float> adaptation;  // L_a; unset: estimated by a pre-pass
  VplImportance importance = VplImportance::kOff;  // importance-based acceptance
};

struct VplFrame {
  VplSet vpls;
  LightTree tree;
  float adaptation = 0;  // L_a
  float c_clamp = 0;
  // Where each came from: "auto" (estimated), "given" (a setting), or for
  // the clamp "off" (given as infinity) and "unlit" (auto, but the pre-pass
  // found no reflected light to adapt to: no clamping).
  std::string adaptation_source, clamp_source;
  double tree_seconds = 0, prepass_seconds = 0;
};

VplFrame PrepareVplFrame(const Scene& scene, const VplFrameSettings& settings);

// The light tree of a frame's VPLs: glossy ones flagged and, in clusters of
// many, bounded by cube maps of their BSDFs.
LightTree BuildLightTree(const Scene& scene, const VplSet& vpls, float c_d,
                         uint32_t map_members = LightTree::kMapMembers);

// L_a (see renderer/image/adaptation.h) from a cheap path-traced pre-pass of
// the light reflected by surfaces — emitters seen directly or through
// mirrors and glass left out — on a 64×64 grid of the image's pixels.
float EstimateAdaptationLuminance(const Scene& scene, uint64_t seed, int max_depth);

}  // namespace bdlc
