// VPL rendering summed over every VPS × VPL pair — the exact value that
// multidimensional lightcuts approximates (ALGORITHM.md eq. 12), for
// standard VPL (eye paths of length 1) or bidirectional lightcuts. Cost
// grows with the VPL count: an oracle for tests and small scenes, not a
// production method.
#pragma once

#include <atomic>

#include "renderer/integrators/integrator.h"
#include "renderer/scene/scene.h"
#include "renderer/vpl/eye_path.h"
#include "renderer/vpl/vpl.h"
#include "renderer/vpl/vpl_terms.h"

namespace bdlc {

struct VplRenderSettings {
  int eye_paths = 64;        // eye paths per pixel
  uint64_t seed = 0;
  int max_depth = -1;        // bounds the eye path's vertices
  // Weights of Walter et al. 2012 (eqs. 4–8): for standard VPL clamping
  // w^C = min(C_clamp / (M T D), 1) and the diffuse-VPL constraint
  // w^D = min(C_D / D, 1) (infinity disables either); with `bidirectional`
  // also w^E and w^μ (C_μ, C_M), or Kollig–Keller's.
  WeightSettings weights;
  // Eye paths beyond their first non-delta vertex (bidirectional lightcuts).
  bool bidirectional = false;
  bool prune = true;  // EyePathSettings::prune
  // Single scattering from point and spot lights on the camera ray also by
  // equiangular sampling (equiangular_technique.h), where the camera is in
  // a homogeneous medium; off only in tests that compare with it.
  bool equiangular = true;
  int subsurface_exits = 1;  // EyePathSettings::subsurface_exits

  EyePathSettings eye() const {
    // Only where the eye path makes a VPS at its first vertex.
    return {max_depth, bidirectional, weights, prune, equiangular && (max_depth < 0 || max_depth > 1),
            subsurface_exits};
  }
};

class VplExhaustive final : public Integrator {
 public:
  VplExhaustive(const Scene& scene, const VplSet& vpls, VplRenderSettings settings);
  std::string name() const override {
    return s_.bidirectional ? "bdlc-exhaustive" : "vpl-exhaustive";
  }
  Color RenderPixel(int x, int y, RenderCounters* counters) const override;

  uint64_t pairs_evaluated() const { return pairs_.load(); }

 private:
  Color ShadeVps(const Vps& vps, RenderCounters* counters) const;

  const Scene& scene_;
  const VplSet& vpls_;
  VplRenderSettings s_;
  std::vector<uint32_t> point_lights_;  // VPLs of point and spot lights (PointLightVpls)
  mutable std::atomic<uint64_t> pairs_{0};
};

}  // namespace bdlc
