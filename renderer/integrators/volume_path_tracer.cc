#include "renderer/integrators/volume_path_tracer.h"

#include <algorithm>

#include "renderer/core/math.h"
#include "renderer/integrators/camera_sample.h"
#include "renderer/scene/medium_transport.h"

namespace bdlc {
namespace {

// Next-event estimation from p: one light chosen by power, through the
// media between. For a direction wi toward the light, `start(wi, &ray, &m)`
// gives the shadow ray and its medium (false: no light from there),
// `f(wi)` the vertex's scattering (phase, or BSDF·cos) and `pdf(wi)` the
// density with which it samples wi itself, for MIS.
template <class Start, class F, class Pdf>
Color EstimateDirect(const Scene& scene, const Vec3& p, Start&& start, F&& f, Pdf&& pdf,
                     Sampler& sampler, RenderCounters* counters) {
  float u_light = sampler.Next1D();
  Vec2 u_point = sampler.Next2D();
  float pmf;
  const Light* light = scene.SampleLight(u_light, &pmf);
  if (!light) return {};
  LightSample ls = light->SampleLi(p, u_point);
  if (!(ls.pdf > 0) || ls.radiance.IsBlack()) return {};
  Ray shadow;
  int medium;
  if (!start(ls.wi, &shadow, &medium)) return {};
  Color fv = f(ls.wi);
  if (fv.IsBlack()) return {};
  Color tr = TransmittanceAlong(scene, shadow, ls.p, medium, light->AtInfinity(), sampler, counters);
  if (tr.IsBlack()) return {};
  float w = ls.delta ? 1.f : PowerHeuristic(pmf * ls.pdf, pdf(ls.wi));
  return fv * tr * ls.radiance * (w / (pmf * ls.pdf));
}

}  // namespace

VolumePathTracer::VolumePathTracer(const Scene& scene, PathTracerSettings settings)
    : scene_(scene), s_(settings) {}

Color VolumePathTracer::RenderPixel(int x, int y, RenderCounters* counters) const {
  const Camera& cam = scene_.camera();
  uint64_t pixel = uint64_t(y) * cam.width() + x;
  double sum[3] = {0, 0, 0};
  for (int i = 0; i < s_.spp; ++i) {
    Sampler sampler(s_.seed, kCameraDomain, pixel, uint64_t(i));
    Ray ray = CameraRay(scene_, x, y, sampler);
    Color L = Li(ray, scene_.camera_medium(), sampler, counters);
    ++counters->camera_samples;
    if (!L.IsFinite()) ++counters->nonfinite_samples;
    for (int c = 0; c < 3; ++c) sum[c] += L[c];
  }
  float inv = 1.f / float(s_.spp);
  return Color(float(sum[0]) * inv, float(sum[1]) * inv, float(sum[2]) * inv);
}

Color VolumePathTracer::Li(Ray ray, int medium, Sampler& sampler, RenderCounters* counters) const {
  Color L(0.f), beta(1.f);
  bool specular = true;     // the last scattering was delta (or none yet)
  bool all_delta = true;    // no non-delta vertex yet
  float scatter_pdf = 0;    // solid-angle pdf of the last phase or BSDF sample
  float eta_scale = 1;
  Vec3 prev_p;
  int depth = 1;
  auto emitted_weight = [&](float light_pdf) {
    return specular ? 1.f : PowerHeuristic(scatter_pdf, light_pdf);
  };
  auto roulette = [&]() {
    if (depth < s_.rr_depth) return true;
    float q = std::min(beta.Max() * eta_scale, 0.95f);
    if (sampler.Next1D() >= q) return false;
    beta *= 1 / q;
    return true;
  };
  for (int crossings = 0; crossings < 4096;) {
    ++counters->rays;
    std::optional<SurfaceHit> hit = scene_.Intersect(ray);
    float t_surface = hit ? hit->t : kInfinity;

    // A free flight through the medium the ray is in.
    if (const Medium* m = scene_.medium(medium)) {
      MediumSample ms = m->SampleDistance(ray.o, ray.d, t_surface, sampler);
      beta *= ms.weight;
      if (beta.IsBlack()) break;
      if (ms.scattered) {
        if (s_.max_depth >= 0 && depth >= s_.max_depth) break;
        const PhaseFunction& phase = m->phase();
        Vec3 p = ray.o + ray.d * ms.t, wo = -ray.d;
        if (s_.max_depth < 0 || depth + 1 <= s_.max_depth) {
          L += beta * EstimateDirect(
                          scene_, p,
                          [&](const Vec3& wi, Ray* r, int* med) {
                            *r = Ray{p, wi};
                            *med = medium;
                            return true;
                          },
                          [&](const Vec3& wi) { return Color(phase.Eval(wo, wi, ms.phase_ctx)); },
                          [&](const Vec3& wi) { return phase.Pdf(wo, wi, ms.phase_ctx); }, sampler, counters);
        } else {
          sampler.Next1D();
          sampler.Next2D();
        }
        std::optional<PhaseSample> ps = phase.Sample(wo, sampler.Next2D(), ms.phase_ctx);
        if (!ps) break;
        beta *= ps->weight;
        specular = false;
        all_delta = false;
        scatter_pdf = ps->pdf;
        prev_p = p;
        if (!roulette()) break;
        ++depth;
        ray = Ray{p, ps->wi};
        continue;
      }
    }

    if (!hit) {
      for (const Light* light : scene_.infinite_lights()) {
        Color Le = light->Background(ray.d);
        if (Le.IsBlack() || (all_delta && !s_.direct_emission)) continue;
        L += beta * Le * emitted_weight(scene_.LightPmf(light) * light->PdfBackground(ray.d));
      }
      break;
    }
    if (!MediumConsistent(scene_, *hit, ray.d, medium)) {
      ++counters->medium_inconsistencies;
      break;
    }
    if (!hit->bsdf) {
      // An index-matched boundary: not a vertex; on in the same direction.
      medium = MediumAfter(scene_, *hit, ray.d, medium);
      ray = MediumRay(*hit, ray.d);
      ++crossings;
      continue;
    }

    Vec3 wo_world = -ray.d;
    if (hit->light) {
      Color Le = hit->light->Emitted(*hit, wo_world);
      if (!Le.IsBlack() && !(all_delta && !s_.direct_emission))
        L += beta * Le * emitted_weight(scene_.LightPmf(hit->light) * hit->light->PdfLi(prev_p, *hit));
    }
    if (s_.max_depth >= 0 && depth >= s_.max_depth) break;
    const Bsdf* bsdf = hit->bsdf;
    hit->FaceFrameTo(wo_world);
    const Frame& frame = hit->frame;
    Vec3 wo = frame.ToLocal(wo_world);
    if (Dot(wo_world, hit->ng) * wo.z <= 0) break;
    BsdfContext ctx{hit->uv, Transport::kRadiance, hit->uv_width};
    const SurfaceHit& h = *hit;

    if (bsdf->HasNonDelta() && (s_.max_depth < 0 || depth + 1 <= s_.max_depth)) {
      L += beta * EstimateDirect(
                      scene_, h.p,
                      [&](const Vec3& wi, Ray* r, int* med) {
                        if (Dot(wi, h.ng) * frame.ToLocal(wi).z <= 0) return false;
                        *r = MediumRay(h, wi);
                        *med = MediumAfter(scene_, h, wi, medium);
                        return true;
                      },
                      [&](const Vec3& wi) { return bsdf->Eval(wo, frame.ToLocal(wi), ctx); },
                      [&](const Vec3& wi) { return bsdf->Pdf(wo, frame.ToLocal(wi), ctx); }, sampler,
                      counters);
    } else {
      // The same numbers are drawn either way, as the surface-only tracer does.
      sampler.Next1D();
      sampler.Next2D();
    }

    float u_lobe = sampler.Next1D();
    Vec2 u_dir = sampler.Next2D();
    std::optional<BsdfSample> bs = bsdf->Sample(wo, u_lobe, u_dir, ctx);
    if (!bs) break;
    Vec3 wi_world = frame.ToWorld(bs->wi);
    if (Dot(wi_world, hit->ng) * bs->wi.z <= 0) break;
    beta *= bs->weight;
    specular = bs->delta;
    all_delta = all_delta && bs->delta;
    scatter_pdf = bs->pdf;
    prev_p = hit->p;
    eta_scale *= bs->eta * bs->eta;
    if (beta.IsBlack()) break;
    if (!roulette()) break;
    ++depth;
    medium = MediumAfter(scene_, *hit, wi_world, medium);
    ray = MediumRay(*hit, wi_world);
  }
  return L;
}

}  // namespace bdlc
