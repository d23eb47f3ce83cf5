// A frame as every process renders it — the coordinator that plans it and
// each worker that renders tiles of it: the finalised scene, the resolved
// settings, for VPL methods the VPL data shared by all pixels, and the
// integrator built from them. Built the same way everywhere, so that a
// pixel's value does not depend on which process rendered it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "renderer/frame/render_settings.h"
#include "renderer/frame/vpl_frame.h"
#include "renderer/integrators/bidir_path_tracer.h"
#include "renderer/integrators/integrator.h"
#include "renderer/integrators/path_tracer.h"
#include "renderer/integrators/volume_path_tracer.h"
#include "renderer/integrators/vpl_lightcuts.h"
#include "renderer/scene/scene.h"

namespace bdlc {

// Held by pointer: the integrator refers to the scene and the VPL data.
struct RenderFrame {
  std::unique_ptr<Scene> scene;
  RenderSettings settings;
  uint64_t seed = 0;
  int max_depth = -1;
  PathTracerSettings pt;           // methods pt and bdpt: spp, depths, seed
  std::optional<VplFrame> vpl;     // method vpl: VPLs, tree, L_a, C_clamp
  std::unique_ptr<Integrator> integrator;

  RenderFrame() = default;
  RenderFrame(const RenderFrame&) = delete;
  RenderFrame& operator=(const RenderFrame&) = delete;
};

// The coordinator's part: applies the settings' resolution to `scene`,
// finalises it and, for VPL methods, traces the VPLs and builds their tree.
std::unique_ptr<RenderFrame> PrepareFrame(std::unique_ptr<Scene> scene, const RenderSettings& settings);

// A worker's part: the same frame from the VPL data the coordinator built
// (no VPL pass, no tree build). `shared` is ignored for methods without VPLs.
std::unique_ptr<RenderFrame> PrepareFrame(std::unique_ptr<Scene> scene,
                                          const RenderSettings& settings,
                                          std::optional<VplFrame> shared);

}  // namespace bdlc
