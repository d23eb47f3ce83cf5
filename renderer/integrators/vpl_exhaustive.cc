#include "renderer/integrators/vpl_exhaustive.h"

#include <algorithm>

#include "renderer/core/rng.h"
#include "renderer/integrators/camera_sample.h"
#include "renderer/vpl/equiangular_technique.h"
#include "renderer/vpl/eye_path.h"
#include "renderer/vpl/vpl_terms.h"

namespace bdlc {

VplExhaustive::VplExhaustive(const Scene& scene, const VplSet& vpls, VplRenderSettings settings)
    : scene_(scene), vpls_(vpls), s_(settings), point_lights_(PointLightVpls(vpls)) {}

Color VplExhaustive::ShadeVps(const Vps& vps, RenderCounters* counters) const {
  Color sum;
  uint64_t pairs = 0;
  for (const Vpl& vpl : vpls_.vpls) {
    PairTerms t = EvaluatePair(scene_, vps, vpl);
    ++pairs;
    if (!t.valid) continue;
    Color c = t.M * t.D * t.T * vpl.I * float(PairWeight(scene_, vps, vpl, t, s_.weights));
    if (c.IsBlack()) continue;
    Color tr = PairTransmittance(scene_, vps, vpl, t, counters);
    if (tr.IsBlack()) continue;
    sum += c * tr;
  }
  pairs_.fetch_add(pairs, std::memory_order_relaxed);
  return sum * vps.S;
}

Color VplExhaustive::RenderPixel(int x, int y, RenderCounters* counters) const {
  const Camera& cam = scene_.camera();
  uint64_t pixel = uint64_t(y) * cam.width() + x;
  double acc[3] = {0, 0, 0};
  float inv_e = 1.f / float(s_.eye_paths);
  for (int e = 0; e < s_.eye_paths; ++e) {
    Sampler sampler(s_.seed, kCameraDomain, pixel, uint64_t(e));
    Ray ray = CameraRay(scene_, x, y, sampler);
    ++counters->camera_samples;
    EyePathSettings eye = s_.eye();
    Color L = TraceEyePath(scene_, ray, Color(inv_e), eye, sampler, counters,
                           [&](const Vps& vps) {
                             ++counters->sensor_points;
                             return ShadeVps(vps, counters);
                           });
    if (eye.equiangular) {
      Sampler eq(s_.seed, kEquiangularDomain, pixel, uint64_t(e));
      L += EquiangularTechnique(scene_, vpls_, point_lights_, ray, scene_.camera_medium(), Color(inv_e),
                                s_.weights, eq, counters);
    }
    if (!L.IsFinite()) ++counters->nonfinite_samples;
    for (int c = 0; c < 3; ++c) acc[c] += L[c];
  }
  return Color(float(acc[0]), float(acc[1]), float(acc[2]));
}

}  // namespace bdlc
