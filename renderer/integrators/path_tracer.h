// Unidirectional path tracing with next-event estimation, multiple
// importance sampling (power heuristic) of BSDF and light samples, and
// Russian roulette — the unbiased reference every other method is measured
// against (--method pt).
#pragma once

#include <cstdint>

#include "renderer/core/rng.h"
#include "renderer/integrators/integrator.h"
#include "renderer/scene/scene.h"

namespace bdlc {

struct PathTracerSettings {
  int spp = 64;
  int max_depth = -1;  // Mitsuba semantics: vertices per path; -1 = unbounded
  int rr_depth = 5;    // first depth at which Russian roulette may stop a path
  uint64_t seed = 0;
  // false: light that reaches the camera from an emitter through delta
  // vertices only (an emitter seen directly or in a mirror) is left out, so
  // only light reflected by a non-delta surface counts.
  bool direct_emission = true;
};

class PathTracer final : public Integrator {
 public:
  PathTracer(const Scene& scene, PathTracerSettings settings);
  std::string name() const override { return "pt"; }
  Color RenderPixel(int x, int y, RenderCounters* counters) const override;

  // Radiance arriving at the camera along `ray`.
  Color Li(Ray ray, Sampler& sampler, RenderCounters* counters) const;

 private:
  const Scene& scene_;
  PathTracerSettings s_;
};

}  // namespace bdlc
