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
// Emission found by the eye path counts in full iff every earlier eye
// vertex is delta (ALGORITHM.md §4); after a non-delta vertex the VPLs on
// the emitters take it, and bidirectional eye paths add what those left
// (VpsWeightState::EmissionWeight, our extension: a light seen in sharp
// gloss keeps its clamped highlight).
#pragma once

#include <cmath>
#include <optional>

#include "renderer/core/packed_unit.h"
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
  // Off only in tests, which show that pruning removes zero-weight pairs only.
  bool prune = true;
};

// The largest D_j of a vertex seen from `wo_world` over every direction light
// can come from (VpsWeightState::Prunable's d_max), for a Lambertian
// surface: D = |ψ·n_s| |ω·n_g| / (π |ψ·n_g|) with the normals rounded as
// EyeVertexDirectionality rounds them, and |ψ·n_s| ≤ |ψ·n_g| + sin δ (δ
// the angle between them) where |ψ·n_g| ≥ kMinLightCosine less the
// rounding of ψ and n_g (< 1e-4 rad each): exact without shading normals.
// Infinity for glossy lobes (no cheap exact bound), which prune only once
// the budget is spent.
inline double MaxDirectionalityOverLight(const SurfaceHit& hit, const Vec3& wo_world) {
  if (hit.bsdf->lobes() != kDiffuseReflection) return kInfinity;
  Vec3 n = PackedUnit(hit.frame.n), ng = PackedUnit(hit.ng);
  double cos_d = std::min(1.0, std::abs(double(Dot(n, ng))));
  double ratio = 1 + std::sqrt(1 - cos_d * cos_d) / (double(kMinLightCosine) - 3e-4);
  return std::abs(double(Dot(wo_world, ng))) * ratio * (1.0001 / 3.14159265358979323846);
}

// M_j, D_j of eye vertex `x` (seen from local `wo`, α_M `alpha`) along
// ψ_j = the direction to `to`, computed as a pair (VPS at x, VPL at `to`)
// computes them — ψ from the two points, as EvaluatePair does — so that the
// next VPS's state holds the very w_{j−1}, M_j and T_j of that technique.
inline VpsWeightState StateAlong(const VpsWeightState& state, const SurfaceHit& x, const Vec3& wo,
                                 const Vec3& wo_world, float alpha, bool delta, const Vec3& psi,
                                 double t, const WeightSettings& s) {
  if (delta) return state.Next(kInfinity, kInfinity, t, true, 0, s);
  double m = WeightScalar(x.bsdf->Eval(wo, x.frame.ToLocal(psi), BsdfContext{x.uv, Transport::kRadiance, x.uv_width}) / alpha);
  double d = WeightScalar(EyeVertexDirectionality(x, psi, wo_world));
  return state.Next(m, d, t, false, state.PrevWeight(d, s), s);
}
inline VpsWeightState StateAfterBounce(const VpsWeightState& state, const SurfaceHit& x,
                                       const Vec3& wo, const Vec3& wo_world, float alpha,
                                       bool delta, const Vec3& to, const WeightSettings& s) {
  Vec3 dir = to - x.p;
  float d2 = LengthSquared(dir);
  double t = d2 > 0 ? double(1 / d2) : kInfinity;  // in float, as PairTerms::T
  if (!(d2 > 0)) return state.Next(kInfinity, kInfinity, t, true, 0, s);
  return StateAlong(state, x, wo, wo_world, alpha, delta, dir / std::sqrt(d2), t, s);
}

// Eye vertices before which delta bounces are not rouletted.
inline constexpr int kDeltaRouletteDepth = 8;

// `shade(const Vps&)` returns the VPS's lit radiance (S included).
template <typename Shade>
Color TraceEyePath(const Scene& scene, Ray ray, Color beta, const EyePathSettings& s,
                   Sampler& sampler, RenderCounters* counters, const Shade& shade) {
  Color L;
  bool all_delta = true;  // every eye vertex so far is delta
  VpsWeightState state;   // of the next VPS; the first keeps the default
  // Bidirectional: the last bounce, whose state waits for the next vertex.
  std::optional<SurfaceHit> from;
  Vec3 from_wo, from_wo_world;
  float from_alpha = 0;
  bool from_delta = false;
  for (int depth = 1;; ++depth) {
    ++counters->rays;
    std::optional<SurfaceHit> hit = scene.Intersect(ray);
    if (!hit) {
      if (all_delta) {
        for (const Light* l : scene.infinite_lights()) L += beta * l->Background(ray.d);
      } else if (from && !scene.infinite_lights().empty()) {
        // The emission technique toward a light at infinity: the segment
        // as a pair with its VPL computes it (ψ its rounded direction, T = 1).
        VpsWeightState at = StateAlong(state, *from, from_wo, from_wo_world, from_alpha, from_delta,
                                       PackedUnit(ray.d), 1, s.weights);
        for (const Light* l : scene.infinite_lights()) {
          double d = WeightScalar(Color(1 / l->InfiniteVplAlpha()));
          double w = at.EmissionWeight(d, s.weights);
          if (w > 0) L += beta * l->Background(ray.d) * float(w);
        }
      }
      break;
    }
    if (from) {
      // T_{j,j+1} of the weights: 1/d², visibility 1 (the ray got here).
      state = StateAfterBounce(state, *from, from_wo, from_wo_world, from_alpha, from_delta, hit->p,
                               s.weights);
      if (!(state.Budget() > 0) && s.prune) {
        ++counters->pruned_subpaths;  // the μ budget is spent (pruning case 1)
        break;
      }
    }
    // ω_j: after a bounce, from the two points, as the technique before
    // (VPS at the last vertex, VPL here) takes the direction to evaluate D_j.
    Vec3 wo_world = -ray.d;
    if (from) {
      Vec3 dir = hit->p - from->p;
      float d2 = LengthSquared(dir);
      if (d2 > 0) wo_world = -(dir / std::sqrt(d2));
    }
    if (hit->light) {
      if (all_delta) {
        L += beta * hit->light->Emitted(*hit, wo_world);
      } else if (s.bidirectional) {
        // The emitter's D toward the last vertex as its VPL computes it
        // (an area light's: cos / π, the normal rounded to PackedUnit).
        Vpl emitter;
        emitter.kind = VplKind::kCosine;
        emitter.n = hit->ng;
        emitter.alpha_d = kPi;
        double d = WeightScalar(VplDirectionality(scene, emitter, wo_world));
        double w = state.EmissionWeight(d, s.weights);
        if (w > 0) L += beta * hit->light->Emitted(*hit, wo_world) * float(w);
      }
    }
    if (s.max_depth >= 0 && depth >= s.max_depth) break;
    hit->FaceFrameTo(wo_world);
    Vec3 wo = hit->frame.ToLocal(wo_world);
    if (Dot(wo_world, hit->ng) * wo.z <= 0) break;
    const Bsdf* bsdf = hit->bsdf;
    BsdfContext ctx{hit->uv, Transport::kRadiance, hit->uv_width};
    float alpha = 0;
    if (bsdf->HasNonDelta()) {
      alpha = bsdf->Albedo(wo, ctx).Max();
      if (alpha > 0) {
        if (s.bidirectional && s.prune &&
            state.Prunable(MaxDirectionalityOverLight(*hit, wo_world), s.weights)) {
          ++counters->pruned_subpaths;
          break;
        }
        L += shade(Vps{*hit, wo, beta * alpha, alpha, state, wo_world});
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
      // Pairs leave out light this near the horizon (kMinLightCosine): so
      // does the eye path, whose later weights pruning bounded without it.
      if (!bs->delta && (!(alpha > 0) || std::abs(Dot(wi_world, hit->ng)) < kMinLightCosine)) break;
      // Russian roulette with the budget along the sampled direction (the
      // state itself waits for the next vertex: StateAfterBounce).
      double ratio = 1;
      if (!bs->delta) {
        VpsWeightState after = StateAfterBounce(state, *hit, wo, wo_world, alpha, false,
                                                hit->p + wi_world, s.weights);
        ratio = after.Budget() / state.Budget();
        if (!(ratio > 0)) ratio = s.prune ? 0 : 1;  // unpruned: on, for weights of 0
      }
      // Delta bounces change no weight and refraction rescales radiance by
      // 1/η² and back: no roulette on the first few, which would only add
      // noise (a glass sphere's paths lose 56 % going in), but on any
      // after, so that a loop of total internal reflection ends.
      float q = bs->delta && depth < kDeltaRouletteDepth
                    ? 1.f
                    : float(std::min(1.0, beta_next.Max() * ratio / beta.Max()));
      if (q < 1) {
        if (!(q > 0) || sampler.Next1D() >= q) break;
        beta_next *= 1 / q;
      }
      all_delta = all_delta && bs->delta;
      from = *hit;
      from_wo = wo;
      from_wo_world = wo_world;
      from_alpha = alpha;
      from_delta = bs->delta;
    }
    beta = beta_next;
    ray = hit->SpawnRay(wi_world);
  }
  return L;
}

}  // namespace bdlc
