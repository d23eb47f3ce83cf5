#include "renderer/integrators/vpl_exhaustive.h"

#include <algorithm>

#include "renderer/core/rng.h"
#include "renderer/vpl/vpl_terms.h"

namespace bdlc {

VplExhaustive::VplExhaustive(const Scene& scene, const VplSet& vpls, VplRenderSettings settings)
    : scene_(scene), vpls_(vpls), s_(settings) {}

Color VplExhaustive::ShadeVps(const Vps& vps, RenderCounters* counters) const {
  Color sum;
  uint64_t pairs = 0;
  for (const Vpl& vpl : vpls_.vpls) {
    PairTerms t = EvaluatePair(scene_, vps, vpl);
    ++pairs;
    if (!t.valid) continue;
    Color mtd = t.M * t.D * t.T;
    // Eq. 4 with w^E = w^μ = 1 (eye paths of length 1).
    float w = 1;
    float m = mtd.Max(), d = t.D.Max();
    if (m > 0) w = std::min(w, s_.c_clamp / m);
    if (d > 0) w = std::min(w, s_.c_d / d);
    Color c = mtd * vpl.I * w;
    if (c.IsBlack()) continue;
    ++counters->shadow_rays;
    if (scene_.Occluded(t.shadow)) continue;
    sum += c;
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
    Vec2 offset = scene_.filter().Sample(sampler.Next2D());
    Ray ray = cam.GenerateRay(Vec2(x + 0.5f + offset.x, y + 0.5f + offset.y), sampler.Next2D());
    ++counters->camera_samples;
    Color beta(inv_e), L;
    // Follow delta bounces; every non-delta vertex becomes a VPS for the
    // non-delta part of its BSDF, and the path goes on only through a delta lobe.
    for (int depth = 1;; ++depth) {
      ++counters->rays;
      std::optional<SurfaceHit> hit = scene_.Intersect(ray);
      if (!hit) {
        for (const Light* l : scene_.infinite_lights()) L += beta * l->Background(ray.d);
        break;
      }
      Vec3 wo_world = -ray.d;
      if (hit->light) L += beta * hit->light->Emitted(*hit, wo_world);
      if (s_.max_depth >= 0 && depth >= s_.max_depth) break;
      Vec3 wo = hit->frame.ToLocal(wo_world);
      if (Dot(wo_world, hit->ng) * wo.z <= 0) break;
      const Bsdf* bsdf = hit->bsdf;
      BsdfContext ctx{hit->uv, Transport::kRadiance};
      if (bsdf->HasNonDelta()) {
        float alpha = bsdf->Albedo(wo, ctx).Max();
        if (alpha > 0) L += ShadeVps(Vps{*hit, wo, beta * alpha, alpha}, counters);
      }
      if (!(bsdf->lobes() & kDeltaLobes)) break;
      float u_lobe = sampler.Next1D();
      std::optional<BsdfSample> bs = bsdf->Sample(wo, u_lobe, sampler.Next2D(), ctx);
      if (!bs || !bs->delta) break;
      Vec3 wi_world = hit->frame.ToWorld(bs->wi);
      if (Dot(wi_world, hit->ng) * bs->wi.z <= 0) break;
      beta *= bs->weight;
      if (beta.IsBlack()) break;
      ray = hit->SpawnRay(wi_world);
    }
    if (!L.IsFinite()) ++counters->nonfinite_samples;
    for (int c = 0; c < 3; ++c) acc[c] += L[c];
  }
  return Color(float(acc[0]), float(acc[1]), float(acc[2]));
}

}  // namespace bdlc
