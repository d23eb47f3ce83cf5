#include "renderer/frame/vpl_frame.h"

#include <chrono>
#include <cmath>
#include <vector>

#include <spdlog/spdlog.h>
#include <tbb/parallel_for.h>

#include "renderer/core/rng.h"
#include "renderer/image/adaptation.h"
#include "renderer/integrators/path_tracer.h"
#include "renderer/integrators/volume_path_tracer.h"
#include "renderer/vpl/vpl_pass.h"
#include "renderer/vpl/vpl_terms.h"

namespace bdlc {
namespace {
double Since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

float EstimateAdaptationLuminance(const Scene& scene, uint64_t seed, int max_depth) {
  // 64×64 pixels spread over the image at 16 spp: fine enough that a lit
  // patch covers more than one 3×3 median window, and cheap (~0.1 s).
  constexpr int kGrid = 64;
  PathTracerSettings ps{.spp = 16, .max_depth = max_depth, .rr_depth = 3,
                        .seed = HashCombine(seed, kPrepassDomain), .direct_emission = false};
  PathTracer surfaces(scene, ps);
  VolumePathTracer media(scene, ps);
  const Integrator& pt = scene.has_media() ? static_cast<const Integrator&>(media) : surfaces;
  int w = scene.camera().width(), h = scene.camera().height();
  std::vector<float> lum(kGrid * kGrid);
  tbb::parallel_for(0, kGrid * kGrid, [&](int i) {
    RenderCounters c;
    int x = std::min(w - 1, int((i % kGrid + 0.5) * w / kGrid));
    int y = std::min(h - 1, int((i / kGrid + 0.5) * h / kGrid));
    lum[i] = pt.RenderPixel(x, y, &c).Luminance();
  });
  return AdaptationLuminance(lum, kGrid, kGrid);
}

LightTree BuildLightTree(const Scene& scene, const VplSet& vpls, float c_d, uint32_t map_members) {
  std::vector<uint8_t> glossy = GlossyFlags(scene, vpls);
  auto bound = [&](const std::vector<uint32_t>& members) {
    std::vector<VplDirectionalityBound> each;
    each.reserve(members.size());
    for (uint32_t i : members) each.emplace_back(scene, vpls.vpls[i]);
    return [each = std::move(each), c_d](const Cone& world) {
      float m = 0;
      for (const VplDirectionalityBound& b : each) m = std::max(m, b.MaxOverCone(world, c_d));
      return m;
    };
  };
  std::vector<uint8_t> delta(vpls.vpls.size());
  for (size_t i = 0; i < delta.size(); ++i)
    delta[i] = RoleOf(scene, vpls.vpls[i]) == VplRole::kDeltaEmitter;
  return LightTree(vpls.vpls, c_d, &glossy, bound, map_members, &delta);
}

VplFrame PrepareVplFrame(const Scene& scene, const VplFrameSettings& s) {
  VplFrame f;
  // Under a clamp, auto leaves acceptance off: the kitchen (docs/kitchen),
  // where most candidates light nothing in view, measured the same noise
  // with and without it, for 45 s more of VPL pass. The clamp cuts the 1/p
  // that kept VPLs carry. Without one it was 22× less relMSE there.
  bool clamped = !s.clamp || std::isfinite(*s.clamp);
  VplImportance importance = s.importance == VplImportance::kAuto && clamped ? VplImportance::kOff : s.importance;
  if (importance == VplImportance::kOn && scene.has_media())
    spdlog::warn("vpl_importance: on is ignored in a scene with media (its sensor points and visibility "
                 "test know none); every VPL is kept");
  f.vpls = TraceVpls(scene, {.target_vpls = s.vpls, .seed = s.seed, .max_depth = s.max_depth,
                             .importance = importance});
  auto t0 = std::chrono::steady_clock::now();
  f.tree = BuildLightTree(scene, f.vpls, s.c_d);
  f.tree.ReorderVpls(&f.vpls.vpls);
  f.tree_seconds = Since(t0);
  auto t1 = std::chrono::steady_clock::now();
  f.adaptation_source = s.adaptation ? "given" : "auto";
  f.adaptation = s.adaptation ? *s.adaptation : EstimateAdaptationLuminance(scene, s.seed, s.max_depth);
  f.prepass_seconds = s.adaptation ? 0 : Since(t1);
  if (s.clamp) {
    f.c_clamp = *s.clamp;
    f.clamp_source = std::isinf(*s.clamp) ? "off" : "given";
  } else if (f.adaptation > 0 && f.vpls.i_avg > 0) {
    // Eq. 6 of Walter et al. 2012: no single VPL adds more than about L_a/800.
    f.c_clamp = float(f.adaptation / (800 * f.vpls.i_avg));
    f.clamp_source = "auto";
  } else {
    // Nothing to adapt to: a clamp of 0 would remove all light.
    f.c_clamp = kInfinity;
    f.clamp_source = "unlit";
  }
  return f;
}

}  // namespace bdlc
