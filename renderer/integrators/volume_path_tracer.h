// Volumetric path tracing (--method pt on a scene with media): the path
// tracer of path_tracer.h with free flights through media (medium.h),
// next-event estimation from medium and surface vertices through media
// and index-matched boundaries, and MIS of phase/BSDF against light
// samples (power heuristic). Each medium scattering counts one bounce
// toward max_depth; null boundaries count none. A scene without media
// uses the surface-only path tracer and pays nothing for these branches.
#pragma once

#include "renderer/integrators/integrator.h"
#include "renderer/integrators/path_tracer.h"
#include "renderer/scene/scene.h"

namespace bdlc {

class VolumePathTracer final : public Integrator {
 public:
  VolumePathTracer(const Scene& scene, PathTracerSettings settings);
  std::string name() const override { return "pt"; }
  Color RenderPixel(int x, int y, RenderCounters* counters) const override;

  // Radiance arriving at the camera along `ray` (unit direction), which
  // starts in `medium`.
  Color Li(Ray ray, int medium, Sampler& sampler, RenderCounters* counters) const;

 private:
  const Scene& scene_;
  PathTracerSettings s_;
};

}  // namespace bdlc
