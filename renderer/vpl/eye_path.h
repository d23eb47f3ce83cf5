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
#include "renderer/scene/medium_transport.h"
#include "renderer/scene/random_line_exits.h"
#include "renderer/scene/scene.h"
#include "renderer/subsurface/subsurface_material.h"
#include "renderer/vpl/bidir_weights.h"
#include "renderer/vpl/equiangular_technique.h"
#include "renderer/vpl/vpl_terms.h"

namespace bdlc {

struct EyePathSettings {
  int max_depth = -1;          // path vertices, Mitsuba semantics (-1: unbounded)
  bool bidirectional = false;  // VPSs beyond the first non-delta vertex
  WeightSettings weights;      // for the VPS states and pruning (bidirectional)
  // Off only in tests, which show that pruning removes zero-weight pairs only.
  bool prune = true;
  // The caller adds the equiangular technique (equiangular_technique.h):
  // the first VPS on the camera ray's first medium piece is tagged for it.
  bool equiangular = false;
  // Bidirectional: exits sampled where a path goes under a subsurface
  // surface, each a VPS with 1/k of the segment's weight; the path goes on
  // from the first (the others end there).
  int subsurface_exits = 1;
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

// The largest D_j of a medium vertex over every direction light can come
// from: its phase function's bound.
inline double MaxDirectionalityOverLight(const Vps& x) {
  if (x.InMedium()) return double(x.phase_fn->MaxEval()) * 1.0001;
  return MaxDirectionalityOverLight(x.hit, x.wo_world);
}

// M_j, D_j of eye vertex `x` along ψ_j = the direction to `to`, computed
// as a pair (VPS at x, VPL at `to`) computes them — ψ from the two points,
// as EvaluatePair does — so that the next VPS's state holds the very
// w_{j−1}, M_j and T_j of that technique. `tau_w` is the segment's τ_w
// (1 without media), which T_j includes as the pair's T τ_w does.
inline VpsWeightState StateAlong(const VpsWeightState& state, const Scene& scene, const Vps& x,
                                 bool delta, const Vec3& psi, double t, const WeightSettings& s) {
  if (delta) return state.Next(kInfinity, kInfinity, t, true, 0, s);
  double m = WeightScalar(VpsMaterial(scene, x, psi));
  double d = WeightScalar(VpsDirectionality(scene, x, psi, x.wo_world));
  return state.Next(m, d, t, false, state.PrevWeight(d, s), s);
}
inline VpsWeightState StateAfterBounce(const VpsWeightState& state, const Scene& scene, const Vps& x,
                                       bool delta, const Vec3& to, float tau_w,
                                       const WeightSettings& s) {
  Vec3 dir = to - x.hit.p;
  float d2 = LengthSquared(dir);
  double t = d2 > 0 ? double(1 / d2 * tau_w) : kInfinity;  // in float, as PairTerms::T · tau_w
  if (!(d2 > 0)) return state.Next(kInfinity, kInfinity, t, true, 0, s);
  return StateAlong(state, scene, x, delta, dir / std::sqrt(d2), t, s);
}

// The D_j bound of a subsurface exit's VPS: its D is 1 whatever the light
// (VpsDirectionality).
inline constexpr double kExitDirectionalityBound = 1.0001;

// Eye vertices before which delta bounces are not rouletted.
inline constexpr int kDeltaRouletteDepth = 8;

// `shade(const Vps&)` returns the VPS's lit radiance (S included).
// kMedia: the scene has media or null boundaries (the path's flights,
// medium vertices and crossings); without, none of it is compiled in.
template <bool kMedia, typename Shade>
Color TraceEyePathIn(const Scene& scene, Ray ray, Color beta, const EyePathSettings& s,
                     Sampler& sampler, RenderCounters* counters, const Shade& shade) {
  Color L;
  bool all_delta = true;  // every eye vertex so far is delta
  VpsWeightState state;   // of the next VPS; the first keeps the default
  int medium = kMedia ? scene.camera_medium() : -1;
  // Bidirectional: the last bounce, whose state waits for the next vertex.
  std::optional<Vps> from;
  bool from_delta = false;
  // τ_w of the segment from `from` to `to` (1 without media).
  auto tau_w = [&](const Vec3& to, bool to_infinity) {
    if constexpr (!kMedia) return 1.f;
    Vec3 d = to_infinity ? to : to - from->hit.p;
    return WeightTransmittanceBetween(scene, from->hit.p, to, MediumToward(scene, *from, d), to_infinity);
  };
  // Bidirectional: the exit of a subsurface segment, the next vertex, which
  // no ray reaches; and a chord's hits.
  std::optional<SurfaceHit> exit;
  float exit_share = 1;  // of the exit's VPS: 1 / subsurface_exits
  std::vector<SurfaceHit> chord_hits;
  for (int depth = 1;; ++depth) {
    std::optional<SurfaceHit> hit;
    // A medium vertex (kMedia only): where, and its phase parameters.
    std::optional<MediumStep> in_medium;
    Vec3 arrived = ray.d;  // unit
    const bool at_exit = exit.has_value();
    if (at_exit) {
      hit = exit;
      exit.reset();
    } else if constexpr (kMedia) {
      MediumStep step = AdvanceThroughMedia(scene, &ray, &medium, &beta, sampler, counters);
      arrived = step.d;
      if (step.kind == MediumStep::Kind::kEnd) break;
      if (step.kind == MediumStep::Kind::kMedium) in_medium = step;
      else if (step.kind == MediumStep::Kind::kSurface) hit = step.hit;
    } else {
      ++counters->rays;
      hit = scene.Intersect(ray);
    }
    if (!hit && !in_medium) {
      if (all_delta) {
        for (const Light* l : scene.infinite_lights()) L += beta * l->Background(arrived);
      } else if (from && !scene.infinite_lights().empty()) {
        // The emission technique toward a light at infinity: the segment
        // as a pair with its VPL computes it (ψ its rounded direction, T = 1).
        Vec3 psi = PackedUnit(arrived);
        VpsWeightState at = StateAlong(state, scene, *from, from_delta, psi, 1 * tau_w(psi, true), s.weights);
        for (const Light* l : scene.infinite_lights()) {
          double d = WeightScalar(Color(1 / l->InfiniteVplAlpha()));
          double w = at.EmissionWeight(d, s.weights);
          if (w > 0) L += beta * l->Background(arrived) * float(w);
        }
      }
      break;
    }
    const Vec3 p = in_medium ? in_medium->hit.p : hit->p;
    if (from) {
      // T_{j,j+1} of the weights: τ_w/d², visibility 1 (the ray got here);
      // after a subsurface segment its own, taken where it was sampled.
      if (!at_exit) state = StateAfterBounce(state, scene, *from, from_delta, p, tau_w(p, false), s.weights);
      if (!(state.Budget() > 0) && s.prune) {
        ++counters->pruned_subpaths;  // the μ budget is spent (pruning case 1)
        break;
      }
    }
    // ω_j: after a bounce, from the two points, as the technique before
    // (VPS at the last vertex, VPL here) takes the direction to evaluate D_j.
    Vec3 wo_world = -arrived;
    if (from) {
      Vec3 dir = p - from->hit.p;
      float d2 = LengthSquared(dir);
      if (d2 > 0) wo_world = -(dir / std::sqrt(d2));
    }
    if constexpr (kMedia) {
      if (in_medium) {
        // A VPS wherever the path scatters in a medium: α_M = σ_s is in
        // beta (the flight's weight), M = f_p (MEDIA.md §4).
        if (s.max_depth >= 0 && depth >= s.max_depth) break;
        Vps v{in_medium->hit, Vec3(), beta, 1.f, state, wo_world, medium,
              &scene.medium(medium)->phase(), in_medium->flight.phase_ctx};
        if (s.equiangular && depth == 1 && in_medium->first_piece && EquiangularApplies(scene, medium)) {
          v.segment_origin = ray.o;  // the camera ray: a first-piece flight leaves it as it was
          v.segment_length = in_medium->piece_length;
          v.segment_t = in_medium->flight.t;
        }
        if (s.bidirectional && s.prune && state.Prunable(MaxDirectionalityOverLight(v), s.weights)) {
          ++counters->pruned_subpaths;
          break;
        }
        L += shade(v);
        if (!s.bidirectional) break;
        std::optional<PhaseSample> ps = v.phase_fn->Sample(wo_world, sampler.Next2D(), v.phase);
        if (!ps) break;
        Color beta_next = beta * ps->weight;
        if (beta_next.IsBlack() || !beta_next.IsFinite()) break;
        VpsWeightState after = StateAfterBounce(state, scene, v, false, p + ps->wi, 1.f, s.weights);
        double ratio = after.Budget() / state.Budget();
        if (!(ratio > 0)) ratio = s.prune ? 0 : 1;
        float q = float(std::min(1.0, beta_next.Max() * ratio / beta.Max()));
        if (q < 1) {
          if (!(q > 0) || sampler.Next1D() >= q) break;
          beta_next *= 1 / q;
        }
        all_delta = false;
        from = v;
        from_delta = false;
        beta = beta_next;
        ray = Ray{p, ps->wi};
        continue;
      }
    }
    if (hit->light && !at_exit) {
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
    // An exit's path arrives from inside; its BSDF needs no direction.
    Vec3 wo(0, 0, 1);
    if (!at_exit) {
      hit->FaceFrameTo(wo_world);
      wo = hit->frame.ToLocal(wo_world);
      if (Dot(wo_world, hit->ng) * wo.z <= 0) break;
    }
    const Bsdf* bsdf = hit->bsdf;
    BsdfContext ctx{hit->uv, Transport::kRadiance, hit->uv_width};
    float alpha = 0;
    if (bsdf->HasNonDelta()) {
      alpha = bsdf->Albedo(wo, ctx).Max();
      if (alpha > 0) {
        double d_max = at_exit ? kExitDirectionalityBound : MaxDirectionalityOverLight(*hit, wo_world);
        if (s.bidirectional && s.prune && state.Prunable(d_max, s.weights)) {
          ++counters->pruned_subpaths;
          break;
        }
        Vps v{*hit, wo, beta * (alpha * (at_exit ? exit_share : 1.f)), alpha, state, wo_world, medium, nullptr, {}};
        v.subsurface_exit = at_exit;
        L += shade(v);
      }
    } else if (const SubsurfaceMaterial* m = AsSubsurface(bsdf)) {
      // A VPS where the path enters: its pairs are subsurface segments to
      // the VPLs where light entered the same shape (EvaluatePair).
      alpha = m->EndWeight(wo.z, ctx).Max();
      if (alpha > 0) L += shade(Vps{*hit, wo, beta * alpha, alpha, state, wo_world, medium, nullptr, {}});
    }
    if (!s.bidirectional && !(bsdf->lobes() & kDeltaLobes)) break;
    std::optional<BsdfSample> bs;
    if (const SubsurfaceMaterial* m = s.bidirectional ? AsSubsurface(bsdf) : nullptr) {
      // The boundary reflects with F_r; otherwise the path goes under the
      // surface to an exit, the next vertex (technique j's pair with a VPL
      // there is a subsurface pair: its M, D_j and T = max π g).
      if (sampler.Next1D() < m->Reflectance(wo.z)) {
        bs = BsdfSample{Vec3(-wo.x, -wo.y, wo.z), Color(1.f), 1, true};
      } else {
        if (!(alpha > 0)) break;
        std::optional<SubsurfaceExitSample> out =
            SampleSubsurfaceExit(scene, *hit, wo_world, *m, sampler, &chord_hits);
        Vps here{*hit, wo, Color(), alpha, state, wo_world, medium, nullptr, {}};
        double mj = WeightScalar(m->EndWeight(wo.z, ctx) * (kInvPi / alpha));
        double dj = WeightScalar(VpsDirectionality(scene, here, Vec3(), wo_world));
        // The state at an exit `r` from here: its T is the segment's.
        auto state_at = [&](float r) -> std::optional<VpsWeightState> {
          double t = double(m->Transit(r).Max());
          if (!(r > 0) || !(t > 0) || !std::isfinite(t)) return std::nullopt;
          return state.Next(mj, dj, t, false, state.PrevWeight(dj, s.weights), s.weights);
        };
        const Color entry_beta = beta * m->EntryWeight(ctx);
        const int k = std::max(1, s.subsurface_exits);
        // The other exits end at their VPS, as the path would shade one
        // (the max-depth test of the vertex after this one, pruning).
        for (int i = 1; i < k && !(s.max_depth >= 0 && depth + 1 >= s.max_depth); ++i) {
          std::optional<SubsurfaceExitSample> more =
              SampleSubsurfaceExit(scene, *hit, wo_world, *m, sampler, &chord_hits);
          if (!more) continue;
          Vec3 back = hit->p - more->hit.p;
          float r = Length(back);
          std::optional<VpsWeightState> at = state_at(r);
          if (!at || (s.prune && at->Prunable(kExitDirectionalityBound, s.weights))) continue;
          Color b = entry_beta * more->weight * (1.f / float(k));
          BsdfContext exit_ctx{more->hit.uv, Transport::kRadiance, more->hit.uv_width};
          float a = more->hit.bsdf->Albedo(Vec3(0, 0, 1), exit_ctx).Max();
          if (!(a > 0) || b.IsBlack() || !b.IsFinite()) continue;
          Vps v{more->hit, Vec3(0, 0, 1), b * a, a, *at, back / r, medium, nullptr, {}};
          v.subsurface_exit = true;
          L += shade(v);
        }
        if (!out) break;
        std::optional<VpsWeightState> at = state_at(Length(out->hit.p - hit->p));
        if (!at) break;
        state = *at;
        beta = entry_beta * out->weight;
        if (beta.IsBlack() || !beta.IsFinite()) break;
        exit_share = 1.f / float(k);
        all_delta = false;
        from = here;
        from_delta = false;
        exit = out->hit;
        continue;
      }
    }
    float u_lobe = sampler.Next1D();
    Vec2 u_dir = sampler.Next2D();
    if (!bs) bs = bsdf->Sample(wo, u_lobe, u_dir, ctx);
    if (!bs || (!s.bidirectional && !bs->delta)) break;
    Vec3 wi_world = hit->frame.ToWorld(bs->wi);
    if (Dot(wi_world, hit->ng) * bs->wi.z <= 0) break;
    Color beta_next = beta * bs->weight;
    if (beta_next.IsBlack() || !beta_next.IsFinite()) break;
    if (s.bidirectional) {
      // Pairs leave out light this near the horizon (kMinLightCosine): so
      // does the eye path, whose later weights pruning bounded without it.
      if (!bs->delta && (!(alpha > 0) || std::abs(Dot(wi_world, hit->ng)) < kMinLightCosine)) break;
      Vps here{*hit, wo, Color(), alpha, state, wo_world, medium, nullptr, {}};
      here.subsurface_exit = at_exit;
      // Russian roulette with the budget along the sampled direction (the
      // state itself waits for the next vertex: StateAfterBounce).
      double ratio = 1;
      if (!bs->delta) {
        VpsWeightState after = StateAfterBounce(state, scene, here, false, hit->p + wi_world, 1.f, s.weights);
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
      from = here;
      from_delta = bs->delta;
    }
    beta = beta_next;
    if constexpr (kMedia) {
      medium = MediumAfter(scene, *hit, wi_world, medium);
      ray = MediumRay(*hit, wi_world);
    } else {
      ray = hit->SpawnRay(wi_world);
    }
  }
  return L;
}

template <typename Shade>
Color TraceEyePath(const Scene& scene, Ray ray, Color beta, const EyePathSettings& s,
                   Sampler& sampler, RenderCounters* counters, const Shade& shade) {
  if (scene.has_media()) return TraceEyePathIn<true>(scene, ray, beta, s, sampler, counters, shade);
  return TraceEyePathIn<false>(scene, ray, beta, s, sampler, counters, shade);
}

}  // namespace bdlc
