#include "renderer/vpl/vpl_frame.h"

#include <chrono>
#include <cmath>
#include <vector>

#include <tbb/parallel_for.h>

#include "renderer/core/rng.h"
#include "renderer/integrators/path_tracer.h"
#include "renderer/vpl/vpl_pass.h"
#include "renderer/vpl/vpl_terms.h"

namespace bdlc {
namespace {
double Since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

float EstimateAdaptationLuminance(const Scene& scene, uint64_t seed, int max_depth) {
  // 32×32 pixels spread over the image at 16 spp: enough samples that the
  // log of a pixel is not dominated by its noise (log is concave: noisy
  // pixels would pull the average down).
  constexpr int kGrid = 32;
  PathTracer pt(scene, {.spp = 16, .max_depth = max_depth, .rr_depth = 3,
                        .seed = HashCombine(seed, kPrepassDomain)});
  int w = scene.camera().width(), h = scene.camera().height();
  std::vector<double> lum(kGrid * kGrid);
  tbb::parallel_for(0, kGrid * kGrid, [&](int i) {
    RenderCounters c;
    int x = std::min(w - 1, int((i % kGrid + 0.5) * w / kGrid));
    int y = std::min(h - 1, int((i / kGrid + 0.5) * h / kGrid));
    lum[i] = std::max(0.0, double(pt.RenderPixel(x, y, &c).Luminance()));
  });
  double mean = 0;
  for (double v : lum) mean += v;  // fixed order: deterministic
  mean /= lum.size();
  if (!(mean > 0)) return 0;
  // Log-average (Reinhard et al. 2002), offset relative to the mean so that
  // black pixels count as very dark at any scene scale.
  double delta = 1e-3 * mean, sum = 0;
  for (double v : lum) sum += std::log(delta + v);
  return float(std::exp(sum / lum.size()));
}

LightTree BuildLightTree(const Scene& scene, const VplSet& vpls, float c_d, uint32_t map_members) {
  std::vector<uint8_t> glossy = GlossyFlags(scene, vpls);
  auto bound = [&](uint32_t i, const Cone& world) {
    return MaxVplDirectionalityOverCone(scene, vpls.vpls[i], world, c_d);
  };
  return LightTree(vpls.vpls, c_d, &glossy, bound, map_members);
}

VplFrame PrepareVplFrame(const Scene& scene, const VplFrameSettings& s) {
  VplFrame f;
  f.vpls = TraceVpls(scene, {.target_vpls = s.vpls, .seed = s.seed, .max_depth = s.max_depth});
  auto t0 = std::chrono::steady_clock::now();
  f.tree = BuildLightTree(scene, f.vpls, s.c_d);
  f.tree.ReorderVpls(&f.vpls.vpls);
  f.tree_seconds = Since(t0);
  auto t1 = std::chrono::steady_clock::now();
  f.adaptation = s.adaptation ? *s.adaptation : EstimateAdaptationLuminance(scene, s.seed, s.max_depth);
  f.prepass_seconds = s.adaptation ? 0 : Since(t1);
  // Eq. 6 of Walter et al. 2012: no single VPL adds more than about L_a/800.
  f.c_clamp = s.clamp ? *s.clamp
                      : (f.vpls.i_avg > 0 ? float(f.adaptation / (800 * f.vpls.i_avg)) : kInfinity);
  return f;
}

}  // namespace bdlc
