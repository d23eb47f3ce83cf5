#include "renderer/frame/render_frame.h"

#include <cmath>
#include <stdexcept>

#include "renderer/core/error.h"

namespace bdlc {
namespace {

std::unique_ptr<RenderFrame> Build(std::unique_ptr<Scene> scene, const RenderSettings& settings,
                                   std::optional<VplFrame> shared, bool make_vpls) {
  auto frame = std::make_unique<RenderFrame>();
  RenderFrame& f = *frame;
  f.settings = settings;
  if (settings.width || settings.height) {
    CameraParams cp = scene->camera().params();
    cp.width = settings.width.value_or(cp.width);
    cp.height = settings.height.value_or(cp.height);
    scene->SetCamera(cp);
  }
  scene->Finalize();
  // Subsurface segments through media are not modelled (the chord and
  // the segment ignore them): refused rather than rendered wrong.
  if (scene->has_subsurface() && scene->has_media())
    ThrowInputError("scene", "subsurface materials in a scene with media are not supported yet");
  const SceneHints& hints = scene->hints();
  f.seed = settings.seed.value_or(hints.seed.value_or(0));
  f.max_depth = settings.max_depth.value_or(hints.max_depth);
  if (!RenderSettings::UsesVpls(settings.method)) {
    f.pt.spp = settings.spp.value_or(hints.spp > 0 ? hints.spp : 64);
    f.pt.max_depth = f.max_depth;
    f.pt.rr_depth = settings.rr_depth.value_or(hints.rr_depth);
    f.pt.seed = f.seed;
    if (settings.method == "bdpt")
      f.integrator = std::make_unique<BidirPathTracer>(
          *scene, BdptSettings{f.pt.spp, f.pt.max_depth, f.pt.rr_depth, f.pt.seed});
    else if (scene->has_media())
      f.integrator = std::make_unique<VolumePathTracer>(*scene, f.pt);
    else
      f.integrator = std::make_unique<PathTracer>(*scene, f.pt);
  } else {
    if (make_vpls) {
      f.vpl = PrepareVplFrame(*scene, {.vpls = settings.vpls, .seed = f.seed,
                                       .max_depth = f.max_depth, .c_d = settings.c_d,
                                       .clamp = settings.clamp, .adaptation = settings.adaptation,
                                       .importance = settings.vpl_importance == "on"    ? VplImportance::kOn
                                                     : settings.vpl_importance == "off" ? VplImportance::kOff
                                                                                        : VplImportance::kAuto});
    } else {
      f.vpl = std::move(shared);
    }
    // The weight-folded bounds rest on Γ ≤ C_D (VpsWeightState::FoldMaterialBound).
    if (std::isfinite(settings.c_mu) && settings.c_mu > settings.c_d)
      ThrowInputError("settings", "c_mu = {} exceeds c_d = {}: bdlc needs C_μ ≤ C_D", settings.c_mu,
                      settings.c_d);
    VplLightcutSettings ls;
    bool kk = settings.method == "bdlc-kk";
    ls.render = {.eye_paths = settings.eye_paths,
                 .seed = f.seed,
                 .max_depth = f.max_depth,
                 .weights = {.c_clamp = f.vpl->c_clamp,
                             .c_d = settings.c_d,
                             .c_mu = settings.c_mu,
                             .c_m = settings.c_m,
                             .kollig_keller = kk},
                 .bidirectional = settings.method == "bdlc" || kk,
                 .subsurface_exits = settings.subsurface_exits};
    ls.error = settings.error;
    ls.max_cut = settings.max_cut;
    // The per-pixel cut's absolute floor (LightcutSettings::floor): a
    // hundredth of mid-grey.
    ls.floor = 0.01f * f.vpl->adaptation;
    ls.multidimensional = settings.cut == "pixel";
    ls.infinite_leaf_chord2 = InfiniteLeafChord2(settings.infinite_leaf);
    f.integrator = std::make_unique<VplLightcuts>(*scene, f.vpl->vpls, f.vpl->tree, ls);
  }
  f.scene = std::move(scene);
  return frame;
}

}  // namespace

std::unique_ptr<RenderFrame> PrepareFrame(std::unique_ptr<Scene> scene,
                                          const RenderSettings& settings) {
  return Build(std::move(scene), settings, std::nullopt, true);
}

std::unique_ptr<RenderFrame> PrepareFrame(std::unique_ptr<Scene> scene,
                                          const RenderSettings& settings,
                                          std::optional<VplFrame> shared) {
  if (RenderSettings::UsesVpls(settings.method) && !shared)
    throw std::invalid_argument("PrepareFrame: a VPL method needs the shared VPL data");
  return Build(std::move(scene), settings, std::move(shared), false);
}

}  // namespace bdlc
