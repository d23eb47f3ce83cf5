#include "renderer/vpl/vpl_pass.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <optional>

#include <tbb/parallel_for.h>

#include "renderer/core/rng.h"
#include "renderer/vpl/vpl_acceptance.h"
#include "renderer/vpl/vpl_terms.h"
#include "renderer/core/render_counters.h"
#include "renderer/materials/bsdf.h"
#include "renderer/media/isotropic_phase.h"
#include "renderer/scene/medium_transport.h"
#include "renderer/scene/random_line_exits.h"
#include "renderer/subsurface/subsurface_material.h"

namespace bdlc {
namespace {

// Light paths of the acceptance pilot (vpl_acceptance.h).
constexpr int kPilotPaths = 1024;

VplKind KindOf(EmitterPattern p) {
  switch (p) {
    case EmitterPattern::kCosine: return VplKind::kCosine;
    case EmitterPattern::kIsotropic: return VplKind::kIsotropic;
    case EmitterPattern::kSpot: return VplKind::kSpot;
    default: return VplKind::kInfinite;
  }
}

// The VPL of a surface vertex lit from `wi` (world, unit), of intensity I.
Vpl SurfaceVpl(const SurfaceHit& hit, const Vec3& wi, const Color& I, float alpha) {
  Vpl v;
  v.kind = VplKind::kSurface;
  v.p = hit.p;
  v.n = hit.frame.n;
  v.ng = hit.ng;
  v.s = hit.frame.s;
  v.wi = wi;
  v.I = I;
  v.uv = hit.uv;
  v.uv_width = hit.uv_width;
  v.index = hit.shape;
  v.alpha_d = alpha;
  return v;
}

Vpl SubsurfaceEntryVpl(const SurfaceHit& hit, const Vec3& wi, const Color& I) {
  Vpl v;
  v.kind = VplKind::kSubsurfaceEntry;
  v.p = hit.p;
  v.n = hit.frame.n;
  v.ng = hit.ng;
  v.wi = wi;
  v.I = I;
  v.index = hit.shape;
  return v;
}

// One light path; appends its VPLs (intensities not yet divided by the
// number of paths). Through media (Scene::has_media) its free flights make
// medium VPLs; without them the path meets surfaces only.
void TracePath(const Scene& scene, const VplPassSettings& s, uint64_t index,
               std::vector<Vpl>* out, RenderCounters* counters) {
  Sampler sampler(s.seed, kLightPathDomain, index, 0);
  float pmf;
  const Light* light = scene.SampleLight(sampler.Next1D(), &pmf);
  if (!light || !(pmf > 0)) return;
  Vec2 u_pos = sampler.Next2D(), u_dir = sampler.Next2D();
  EmissionSample e = light->SampleLe(u_pos, u_dir);
  if (!e.valid || e.weight.IsBlack()) return;

  Vpl emitter;
  emitter.kind = KindOf(e.pattern);
  emitter.p = e.p;
  emitter.n = e.n;
  emitter.ng = e.n;
  emitter.I = e.vpl_intensity / pmf;
  emitter.alpha_d = e.vpl_alpha_d;
  for (uint32_t i = 0; i < scene.lights().size(); ++i)
    if (scene.lights()[i].get() == light) emitter.index = i;
  out->push_back(emitter);

  // Light vertex j (the emitter is 0) lights camera paths of j + 2 segments.
  int max_vertex = s.max_depth < 0 ? 1 << 20 : s.max_depth - 2;
  const bool media = scene.has_media();
  int medium = media ? scene.LightMedium(light) : -1;
  Color beta = e.weight / pmf;
  // The throughput Russian roulette compares with: the last vertex's, so
  // that flights' albedo is rouletted too (in vacuum it is beta itself).
  Color beta_before = beta;
  std::vector<SurfaceHit> exits;  // a subsurface chord's hits
  Vec3 origin = emitter.kind == VplKind::kCosine ? OffsetRayOrigin(e.p, e.p_error, e.n, e.d) : e.p;
  Ray ray{origin, e.d};
  for (int vertex = 1; vertex <= max_vertex; ++vertex) {
    std::optional<SurfaceHit> hit;
    Color next;
    if (media) {
      MediumStep step = AdvanceThroughMedia(scene, &ray, &medium, &beta, sampler, counters);
      if (step.kind == MediumStep::Kind::kMedium) {
        const Vec3 wi_world = -step.d;
        out->push_back(MediumVpl(step.hit.p, wi_world, medium, step.flight.phase_ctx, beta));
        if (vertex == max_vertex) break;
        std::optional<PhaseSample> ps =
            scene.medium(medium)->phase().Sample(wi_world, sampler.Next2D(), step.flight.phase_ctx);
        if (!ps) break;
        next = beta * ps->weight;
        float q = std::min(1.f, next.Max() / beta_before.Max());
        if (!(q > 0) || !next.IsFinite() || sampler.Next1D() >= q) break;
        beta = beta_before = next / q;
        ray = Ray{step.hit.p, ps->wi};
        continue;
      }
      if (step.kind != MediumStep::Kind::kSurface) break;
      hit = step.hit;
    } else {
      hit = scene.Intersect(ray);
      if (!hit) break;
    }
    Vec3 wi_world = -Normalize(ray.d);  // toward where the light came from
    hit->FaceFrameTo(wi_world);
    const Frame& frame = hit->frame;
    Vec3 wi = frame.ToLocal(wi_world);
    if (Dot(wi_world, hit->ng) * wi.z <= 0) break;  // shading normal disagrees: no light
    const Bsdf* bsdf = hit->bsdf;
    BsdfContext ctx{hit->uv, Transport::kImportance, hit->uv_width};
    if (bsdf->HasNonDelta()) {
      float alpha = bsdf->Albedo(wi, ctx).Max();
      if (alpha > 0) out->push_back(SurfaceVpl(*hit, wi_world, beta * alpha, alpha));
    }
    std::optional<BsdfSample> bs;
    if (const SubsurfaceMaterial* m = AsSubsurface(bsdf)) {
      // Where light enters: a VPL for the subsurface connection, always
      // (s(y, wi) / |cos| in its intensity: the path's flux holds the
      // cosine); then the boundary reflects with F_r, or the light leaves at
      // an exit, a VPL of its own that scatters by the exit's BSDF.
      Color s = m->EndWeight(wi.z, ctx) * kInvPi;
      if (!s.IsBlack()) out->push_back(SubsurfaceEntryVpl(*hit, wi_world, beta * s));
      if (vertex == max_vertex) break;
      if (sampler.Next1D() < m->Reflectance(wi.z)) {
        bs = BsdfSample{Vec3(-wi.x, -wi.y, wi.z), Color(1.f), 1, true};
      } else {
        std::optional<SubsurfaceExitSample> exit =
            SampleSubsurfaceExit(scene, *hit, wi_world, *m, sampler, &exits);
        if (!exit) break;
        beta = beta_before = beta * m->EntryWeight(ctx) * exit->weight;
        if (!beta.IsFinite() || beta.IsBlack()) break;
        *hit = exit->hit;
        wi_world = hit->frame.n;  // the exit's BSDF needs no direction of arrival
        wi = Vec3(0, 0, 1);
        bsdf = hit->bsdf;
        ctx = BsdfContext{hit->uv, Transport::kImportance, hit->uv_width};
        float alpha = bsdf->Albedo(wi, ctx).Max();
        if (alpha > 0) out->push_back(SurfaceVpl(*hit, wi_world, beta * alpha, alpha));
        if (++vertex >= max_vertex) break;
      }
    } else if (vertex == max_vertex) {
      break;
    }
    float u_lobe = sampler.Next1D();
    Vec2 u_dir = sampler.Next2D();
    if (!bs) bs = bsdf->Sample(wi, u_lobe, u_dir, ctx);
    if (!bs) break;
    Vec3 wo_world = frame.ToWorld(bs->wi);
    float cos_o_g = Dot(wo_world, hit->ng);
    if (cos_o_g * bs->wi.z <= 0) break;
    // Adjoint BSDF with shading normals (Veach 1997, eq. 5.19).
    float correction = std::abs(wi.z * cos_o_g) / std::abs(Dot(wi_world, hit->ng) * bs->wi.z);
    next = beta * bs->weight * correction;
    // Russian roulette by the change of flux: surviving paths keep about the
    // flux they had, so VPL intensities stay nearly equal.
    float q = std::min(1.f, next.Max() / beta_before.Max());
    if (!(q > 0) || !next.IsFinite() || sampler.Next1D() >= q) break;
    beta = beta_before = next / q;
    if (media) {
      medium = MediumAfter(scene, *hit, wo_world, medium);
      ray = MediumRay(*hit, wo_world);
    } else {
      ray = hit->SpawnRay(wo_world);
    }
  }
}

// Every path from a point, spot or directional light starts with the same
// VPL: one position (or direction), one pattern, equal intensity. N of them
// contribute exactly what one with their summed intensity does — the weight
// depends on M T D only, the same for all — so each such light keeps one.
// Left apart, a spot's 10^5 coincident VPLs form clusters that no split can
// shrink, and a cut refines through all of them wherever the beam is dark.
// Sums run in path order, in double (10^6 terms): deterministic.
void MergeDeltaEmitterVpls(const Scene& scene, std::vector<Vpl>* vpls) {
  size_t n = scene.lights().size();
  std::vector<int64_t> merged_at(n, -1);
  std::vector<std::array<double, 3>> sum(n, {0, 0, 0});
  size_t out = 0;
  for (size_t i = 0; i < vpls->size(); ++i) {
    const Vpl& v = (*vpls)[i];
    if (RoleOf(scene, v) == VplRole::kDeltaEmitter) {
      for (int c = 0; c < 3; ++c) sum[v.index][c] += v.I[c];
      if (merged_at[v.index] >= 0) continue;
      merged_at[v.index] = int64_t(out);
    }
    (*vpls)[out++] = v;
  }
  vpls->resize(out);
  for (size_t l = 0; l < n; ++l)
    if (merged_at[l] >= 0)
      (*vpls)[size_t(merged_at[l])].I = Color(float(sum[l][0]), float(sum[l][1]), float(sum[l][2]));
}

}  // namespace

std::vector<uint8_t> GlossyFlags(const Scene& scene, const VplSet& set) {
  std::vector<uint8_t> flags(set.vpls.size(), 0);
  for (size_t i = 0; i < flags.size(); ++i) {
    const Vpl& v = set.vpls[i];
    if (v.kind == VplKind::kMedium) {
      flags[i] = !dynamic_cast<const IsotropicPhase*>(&scene.medium(int(v.index))->phase());
      continue;
    }
    if (v.kind != VplKind::kSurface) continue;
    uint32_t lobes = VplBsdf(scene, v).lobes();
    // Only a pure Lambertian has D ∝ cos.
    flags[i] = (lobes & kGlossyTransmission) ? 2 : lobes != kDiffuseReflection;
  }
  return flags;
}

VplSet TraceVpls(const Scene& scene, const VplPassSettings& s) {
  auto start = std::chrono::steady_clock::now();
  VplSet set;
  if (scene.lights().empty()) return set;
  std::vector<std::vector<Vpl>> per_path(s.batch);
  std::vector<std::vector<double>> phi(s.batch);
  std::vector<RenderCounters> per_counters(s.batch);
  std::optional<VplAcceptance> acceptance;
  // Not through media: its sensor points and visibility test know none.
  if (s.importance != VplImportance::kOff && !scene.has_media()) {
    acceptance.emplace(scene, s.seed);
    if (acceptance->empty()) acceptance.reset();
  }
  auto is_delta_emitter = [&](const Vpl& v) { return RoleOf(scene, v) == VplRole::kDeltaEmitter; };
  if (acceptance) {
    // A pilot of its own light paths (indices apart from the pass's) sets
    // Φ̄ and, for auto, whether acceptance helps: where at least half of
    // the candidates light none of the sensor points they were tested
    // against (light that ends out of view). Elsewhere it would only trade
    // VPLs between lit places. Its VPLs are not kept: a fixed cost, small
    // beside any frame's pixel pass.
    constexpr uint64_t kPilotIndex = uint64_t(1) << 62;
    std::vector<std::vector<double>> per(kPilotPaths);
    tbb::parallel_for(0, kPilotPaths, [&](int i) {
      std::vector<Vpl> path;
      RenderCounters ignored;
      TracePath(scene, s, kPilotIndex + uint64_t(i), &path, &ignored);
      for (size_t k = 0; k < path.size(); ++k) {
        if (is_delta_emitter(path[k])) continue;
        Sampler sampler(s.seed, kVplAcceptanceDomain, kPilotIndex + uint64_t(i), k);
        per[i].push_back(acceptance->Contribution(path[k], sampler));
      }
    });
    double sum = 0, n = 0, unseen = 0;
    for (const auto& path : per)
      for (double f : path) sum += f, ++n, unseen += f == 0;
    acceptance->SetMean(n > 0 ? sum / n : 0);
    if (!(acceptance->mean() > 0) || (s.importance == VplImportance::kAuto && unseen < 0.5 * n))
      acceptance.reset();
  }
  // The target counts the VPLs kept: those on point, spot and directional
  // lights merge into one per light (MergeDeltaEmitterVpls). Scenes whose
  // paths keep nothing new (a delta light over nothing, or direct light
  // only from delta lights) stop after 16 such batches in a row.
  std::vector<uint8_t> delta_seen(scene.lights().size(), 0);
  uint64_t kept = 0, candidates = 0, accepted = 0;
  int barren = 0;
  while (kept < s.target_vpls && barren < 16) {
    uint64_t kept_before = kept;
    uint64_t first = set.paths;
    tbb::parallel_for(0, s.batch, [&](int i) {
      per_path[i].clear();
      phi[i].clear();
      TracePath(scene, s, first + uint64_t(i), &per_path[i], &per_counters[i]);
      if (!acceptance) return;
      // Each VPL's Φ and its acceptance draw from (seed, path, vertex).
      for (size_t k = 0; k < per_path[i].size(); ++k) {
        Sampler sampler(s.seed, kVplAcceptanceDomain, first + uint64_t(i), k);
        const Vpl& v = per_path[i][k];
        phi[i].push_back(is_delta_emitter(v) ? -1 : acceptance->Contribution(v, sampler));
      }
    });
    for (int i = 0; i < s.batch; ++i) {
      std::vector<Vpl>& path = per_path[i];
      if (acceptance) {
        size_t out = 0;
        for (size_t k = 0; k < path.size(); ++k) {
          Vpl v = path[k];
          if (phi[i][k] >= 0) {
            ++candidates;
            // Its own stream, apart from the one Contribution drew from.
            Sampler draw(s.seed, kVplAcceptanceDomain, first + uint64_t(i), k | (uint64_t(1) << 63));
            float p = acceptance->Probability(phi[i][k]);
            if (draw.Next1D() >= p) continue;
            ++accepted;
            v.I *= 1 / p;
          }
          path[out++] = v;
        }
        path.resize(out);
      }
      for (const Vpl& v : path) {
        if (!is_delta_emitter(v)) ++kept;
        else if (!delta_seen[v.index]) kept += (delta_seen[v.index] = 1);
      }
      set.vpls.insert(set.vpls.end(), path.begin(), path.end());
    }
    for (RenderCounters& c : per_counters) {
      set.medium_inconsistencies += c.medium_inconsistencies;
      c = RenderCounters();
    }
    set.paths += uint64_t(s.batch);
    barren = kept > kept_before ? 0 : barren + 1;
  }
  set.importance = acceptance.has_value();
  set.acceptance = candidates > 0 ? double(accepted) / double(candidates) : 1;
  double sum = 0;
  float inv = 1.f / float(set.paths);
  for (Vpl& v : set.vpls) {
    v.I *= inv;
    sum += v.I.Luminance();
  }
  // The mean over light-path vertices, before merging (C_clamp's I_avg).
  set.i_avg = set.vpls.empty() ? 0 : sum / double(set.vpls.size());
  set.vertices = set.vpls.size();
  MergeDeltaEmitterVpls(scene, &set.vpls);
  set.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return set;
}

}  // namespace bdlc
