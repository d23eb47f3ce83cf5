// The eye side of standard VPL rendering: an eye ray followed through delta
// bounces; every non-delta vertex becomes a VPS, shaded by the caller, for
// the non-delta part of its BSDF, and the path continues only through a
// delta lobe. Light seen directly (or through delta bounces) is added here.
#pragma once

#include <optional>

#include "renderer/core/rng.h"
#include "renderer/core/render_counters.h"
#include "renderer/materials/bsdf.h"
#include "renderer/scene/scene.h"
#include "renderer/vpl/vpl_terms.h"

namespace bdlc {

// `shade(const Vps&)` returns the VPS's lit radiance (S included).
template <typename Shade>
Color TraceEyePath(const Scene& scene, Ray ray, Color beta, int max_depth, Sampler& sampler,
                   RenderCounters* counters, const Shade& shade) {
  Color L;
  for (int depth = 1;; ++depth) {
    ++counters->rays;
    std::optional<SurfaceHit> hit = scene.Intersect(ray);
    if (!hit) {
      for (const Light* l : scene.infinite_lights()) L += beta * l->Background(ray.d);
      break;
    }
    Vec3 wo_world = -ray.d;
    if (hit->light) L += beta * hit->light->Emitted(*hit, wo_world);
    if (max_depth >= 0 && depth >= max_depth) break;
    Vec3 wo = hit->frame.ToLocal(wo_world);
    if (Dot(wo_world, hit->ng) * wo.z <= 0) break;
    const Bsdf* bsdf = hit->bsdf;
    BsdfContext ctx{hit->uv, Transport::kRadiance};
    if (bsdf->HasNonDelta()) {
      float alpha = bsdf->Albedo(wo, ctx).Max();
      if (alpha > 0) L += shade(Vps{*hit, wo, beta * alpha, alpha});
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
  return L;
}

}  // namespace bdlc
