// Bidirectional path tracing (--method bdpt; Veach 1997, ch. 10): for each
// camera sample an eye subpath and a light subpath, both continued by BSDF
// sampling and ended by Russian roulette, and every way of joining a prefix
// of one to a prefix of the other, weighted by the balance heuristic
// (bdpt_weights.h). Unbiased: the second reference beside pt, and the
// method the bidirectional lightcuts paper is compared with.
//
// Strategies: s ≥ 0 light vertices with t ≥ 2 eye vertices (the camera and
// at least its first hit). s = 0 is an eye subpath reaching an emitter (or
// escaping to a light at infinity), s = 1 a light sampled from the eye
// vertex (pt's next-event estimation), s ≥ 2 a segment joining the two.
// Left out is t = 1, light subpaths joined to the camera (light tracing):
// its samples land in any pixel, while a pixel here is the mean of its own
// samples (PixelFilter), which keeps tiles independent and a frame
// bit-identical over any number of workers. The weights are over the
// strategies used, so the estimate stays unbiased; what only t = 1 could
// sample — light from a point, spot or directional light through delta
// vertices onto a diffuse surface seen directly — pt does not render either.
#pragma once

#include <cstdint>

#include "renderer/integrators/integrator.h"
#include "renderer/scene/scene.h"

namespace bdlc {

struct BdptSettings {
  int spp = 64;
  int max_depth = -1;  // segments per path, Mitsuba semantics; -1 = unbounded
  int rr_depth = 5;    // first bounce at which Russian roulette may end a subpath
  uint64_t seed = 0;
};

class BidirPathTracer final : public Integrator {
 public:
  BidirPathTracer(const Scene& scene, BdptSettings settings);
  std::string name() const override { return "bdpt"; }
  Color RenderPixel(int x, int y, RenderCounters* counters) const override;

 private:
  const Scene& scene_;
  BdptSettings s_;
};

}  // namespace bdlc
