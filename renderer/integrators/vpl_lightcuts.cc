#include "renderer/integrators/vpl_lightcuts.h"

#include "renderer/core/rng.h"
#include "renderer/integrators/camera_sample.h"
#include "renderer/vpl/eye_path.h"

namespace bdlc {

VplLightcuts::VplLightcuts(const Scene& scene, const VplSet& vpls, const LightTree& tree,
                           VplLightcutSettings settings)
    : scene_(scene), vpls_(vpls), tree_(tree), s_(settings) {}

Color VplLightcuts::RenderPixel(int x, int y, RenderCounters* counters) const {
  const Camera& cam = scene_.camera();
  const VplRenderSettings& r = s_.render;
  uint64_t pixel = uint64_t(y) * cam.width() + x;
  double acc[3] = {0, 0, 0};
  float inv_e = 1.f / float(r.eye_paths);
  for (int e = 0; e < r.eye_paths; ++e) {
    Sampler sampler(r.seed, kCameraDomain, pixel, uint64_t(e));
    Ray ray = CameraRay(scene_, x, y, sampler);
    ++counters->camera_samples;
    LightcutSettings lc{s_.error, s_.max_cut, r.c_clamp, r.c_d, uint32_t(e % s_.representatives),
                        s_.floor};
    Color L = TraceEyePath(scene_, ray, Color(inv_e), r.max_depth, sampler, counters,
                           [&](const Vps& vps) {
                             LightcutStats st;
                             Color c = SolveLightcut(scene_, vpls_, tree_, vps, lc, &st);
                             counters->shadow_rays += st.shadow_rays;
                             cut_total_.fetch_add(st.cut_size, std::memory_order_relaxed);
                             cuts_.fetch_add(1, std::memory_order_relaxed);
                             pairs_.fetch_add(st.pairs, std::memory_order_relaxed);
                             uint64_t prev = cut_max_.load(std::memory_order_relaxed);
                             while (st.cut_size > prev &&
                                    !cut_max_.compare_exchange_weak(prev, st.cut_size)) {
                             }
                             return c;
                           });
    if (!L.IsFinite()) ++counters->nonfinite_samples;
    for (int c = 0; c < 3; ++c) acc[c] += L[c];
  }
  return Color(float(acc[0]), float(acc[1]), float(acc[2]));
}

}  // namespace bdlc
