// VPL rendering with lightcuts — standard (eye paths of length 1, `vpl`) or
// bidirectional (`bdlc`, `bdlc-kk`: VPSs along eye paths, ALGORITHM.md §4):
// one multidimensional cut per pixel over (gather tree of its VPSs × light
// tree), the default, or one cut per VPS (more accurate for ~10× the
// pairs). Every VPS of eye path i uses the light tree's representative set
// i mod 64.
#pragma once


#include "renderer/integrators/integrator.h"
#include "renderer/integrators/vpl_exhaustive.h"
#include "renderer/lightcuts/lightcut_solver.h"
#include "renderer/lightcuts/multidim_solver.h"

namespace bdlc {

struct VplLightcutSettings {
  VplRenderSettings render;
  float error = 0.02f;
  int max_cut = 20000;
  float floor = 0;          // see LightcutSettings::floor
  int representatives = 64;
  float infinite_leaf_chord2 = 0;  // see LightcutSettings
  // One cut per pixel over (gather × light); false: one per VPS. The
  // per-VPS cuts are within the error threshold of the exhaustive sum far
  // more often (lightcut_test states both fractions) for ~10× the pairs.
  bool multidimensional = true;
};

class VplLightcuts final : public Integrator {
 public:
  VplLightcuts(const Scene& scene, const VplSet& vpls, const LightTree& tree,
               VplLightcutSettings settings);
  std::string name() const override {
    if (!s_.render.bidirectional) return "vpl";
    return s_.render.weights.kollig_keller ? "bdlc-kk" : "bdlc";
  }
  Color RenderPixel(int x, int y, RenderCounters* counters) const override;

  // Counts its cuts, pairs and VPSs into the pixel's RenderCounters.

 private:
  void RecordCut(uint64_t size, RenderCounters* counters) const;

  const Scene& scene_;
  const VplSet& vpls_;
  const LightTree& tree_;
  VplLightcutSettings s_;
  std::vector<uint32_t> point_lights_;  // VPLs of point and spot lights (PointLightVpls)
  SubsurfaceTransitBound subsurface_;  // the subsurface materials' terms over clusters
};

}  // namespace bdlc
