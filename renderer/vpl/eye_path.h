// The eye side of VPL rendering: an eye ray followed from the camera, each
// non-delta vertex a VPS shaded by the caller for the non-delta part of its
// BSDF.
//
// Standard VPL (`bidirectional` false): the path goes on only through delta
// lobes, so every VPS is the first non-delta vertex of its path.
// Bidirectional lightcuts: the path goes on through every lobe (BSDF
// sampling), each VPS carrying its VpsWeightState (ALGORITHM.md §4b), until
// pruning proves every later weight 0, Russian roulette ends it, or the
// depth limit. Russian roulette keeps S × budget about constant, the budget
// being what the later techniques can still take (VpsWeightState::Budget):
// it rescales S only and never changes a weight.
//
// Emission found by the eye path counts iff every earlier eye vertex is
// delta (ALGORITHM.md §4): no technique covers it otherwise (w_0 = 0), and
// after a non-delta vertex the VPLs on the emitters do.
#pragma once

#include <cmath>
#include <optional>

#include "renderer/core/rng.h"
#include "renderer/core/render_counters.h"
#include "renderer/materials/bsdf.h"
#include "renderer/scene/scene.h"
#include "renderer/vpl/bidir_weights.h"
#include "renderer/vpl/vpl_terms.h"

namespace bdlc {

struct EyePathSettings {
  int max_depth = -1;          // path vertices, Mitsuba semantics (-1: unbounded)
  bool bidirectional = false;  // VPSs beyond the first non-delta vertex
  WeightSettings weights;      // for the VPS states and pruning (bidirectional)
};

// The largest D_j of a vertex seen from `wo_world` over every direction light
// can come from (VpsWeightState::Prunable's d_max): exact for a Lambertian
// surface without shading normals, |ω·n_g| / π; infinity otherwise (a
// shading normal makes D unbounded at grazing light, and glossy lobes have
// no cheap exact bound), which prunes only once the budget is spent.
inline double MaxDirectionalityOverLight(const SurfaceHit& hit, const Vec3& wo_world) {
  if (hit.bsdf->lobes() != kDiffuseReflection || !(hit.frame.n == hit.ng)) return kInfinity;
  return std::abs(Dot(wo_world, hit.ng)) * (1 / 3.14159265358979323846) * 1.0001;
}

// `shade(const Vps&)` returns the VPS's lit radiance (S included).
template <typename Shade>
Color TraceEyePath(const Scene& scene, Ray ray, Color beta, const EyePathSettings& s,
                   Sampler& sampler, RenderCounters* counters, const Shade& shade) {
  Color L;
  bool all_delta = true;  // every eye vertex so far is delta
  VpsWeightState state;   // of the next VPS; the first keeps the default
  VpsWeightState next;    // bidirectional: the state after the sampled bounce
  bool pending = false;   // `next` waits for T of the segment to the next hit
  Vec3 from;              // the previous vertex (for that T)
  for (int depth = 1;; ++depth) {
    ++counters->rays;
    std::optional<SurfaceHit> hit = scene.Intersect(ray);
    if (!hit) {
      if (all_delta)
        for (const Light* l : scene.infinite_lights()) L += beta * l->Background(ray.d);
      break;
    }
    if (pending) {
      // T_{j,j+1} of the weights: 1/d², visibility 1 (the ray got here).
      float d2 = LengthSquared(hit->p - from);
      next.t_prev = d2 > 0 ? 1 / double(d2) : kInfinity;
      state = next;
      pending = false;
    }
    Vec3 wo_world = -ray.d;
    if (all_delta && hit->light) L += beta * hit->light->Emitted(*hit, wo_world);
    if (s.max_depth >= 0 && depth >= s.max_depth) break;
    Vec3 wo = hit->frame.ToLocal(wo_world);
    if (Dot(wo_world, hit->ng) * wo.z <= 0) break;
    const Bsdf* bsdf = hit->bsdf;
    BsdfContext ctx{hit->uv, Transport::kRadiance};
    float alpha = 0;
    if (bsdf->HasNonDelta()) {
      alpha = bsdf->Albedo(wo, ctx).Max();
      if (alpha > 0) {
        if (s.bidirectional &&
            state.Prunable(MaxDirectionalityOverLight(*hit, wo_world), s.weights)) {
          ++counters->pruned_subpaths;
          break;
        }
        L += shade(Vps{*hit, wo, beta * alpha, alpha, state});
      }
    }
    if (!s.bidirectional && !(bsdf->lobes() & kDeltaLobes)) break;
    float u_lobe = sampler.Next1D();
    std::optional<BsdfSample> bs = bsdf->Sample(wo, u_lobe, sampler.Next2D(), ctx);
    if (!bs || (!s.bidirectional && !bs->delta)) break;
    Vec3 wi_world = hit->frame.ToWorld(bs->wi);
    if (Dot(wi_world, hit->ng) * bs->wi.z <= 0) break;
    Color beta_next = beta * bs->weight;
    if (beta_next.IsBlack() || !beta_next.IsFinite()) break;
    if (s.bidirectional) {
      // M_j, D_j at the sampled ψ_j, as the techniques compute them
      // (∞ at a delta bounce), and w_{j−1}, which D_j fixes.
      double m = kInfinity, d = kInfinity, w_prev = 0;
      if (!bs->delta) {
        if (!(alpha > 0)) break;
        m = WeightScalar(bsdf->Eval(wo, bs->wi, ctx) / alpha);
        float alpha_d = DirectionalityNorm(*bsdf, bs->wi, hit->uv);
        d = WeightScalar(
            SurfaceDirectionality(*bsdf, hit->frame, hit->ng, hit->uv, wi_world, wo_world, alpha_d));
        w_prev = state.PrevWeight(d, s.weights);
      }
      next = state.Next(m, d, 0, bs->delta, w_prev, s.weights);
      double budget = next.Budget();
      if (!(budget > 0)) {
        ++counters->pruned_subpaths;  // the μ budget is spent (pruning case 1)
        break;
      }
      float q = float(std::min(1.0, beta_next.Max() * budget / (beta.Max() * state.Budget())));
      if (q < 1) {
        if (!(q > 0) || sampler.Next1D() >= q) break;
        beta_next *= 1 / q;
      }
      all_delta = all_delta && bs->delta;
      pending = true;
      from = hit->p;
    }
    beta = beta_next;
    ray = hit->SpawnRay(wi_world);
  }
  return L;
}

}  // namespace bdlc
