#include "renderer/integrators/path_tracer.h"

#include <algorithm>

#include "renderer/core/math.h"
#include "renderer/integrators/camera_sample.h"
#include "renderer/scene/random_line_exits.h"

namespace bdlc {

PathTracer::PathTracer(const Scene& scene, PathTracerSettings settings)
    : scene_(scene), s_(settings) {}

Color PathTracer::RenderPixel(int x, int y, RenderCounters* counters) const {
  const Camera& cam = scene_.camera();
  uint64_t pixel = uint64_t(y) * cam.width() + x;
  double sum[3] = {0, 0, 0};
  for (int i = 0; i < s_.spp; ++i) {
    Sampler sampler(s_.seed, kCameraDomain, pixel, uint64_t(i));
    Ray ray = CameraRay(scene_, x, y, sampler);
    Color L = Li(ray, sampler, counters);
    ++counters->camera_samples;
    // Never masked: a non-finite sample is a bug to fix at its source, so it
    // reaches the pixel, is counted, and the tests fail on it.
    if (!L.IsFinite()) ++counters->nonfinite_samples;
    for (int c = 0; c < 3; ++c) sum[c] += L[c];
  }
  float inv = 1.f / float(s_.spp);
  return Color(float(sum[0]) * inv, float(sum[1]) * inv, float(sum[2]) * inv);
}

Color PathTracer::Li(Ray ray, Sampler& sampler, RenderCounters* counters) const {
  Color L(0.f), beta(1.f);
  bool specular = true;   // previous bounce was delta (or this is the camera ray)
  bool all_delta = true;  // no non-delta vertex yet: emission found now is direct
  float bsdf_pdf = 0;     // solid-angle pdf of the previous BSDF sample
  float eta_scale = 1;    // undoes radiance scaling at refractions for roulette
  Vec3 prev_p;
  std::vector<SurfaceHit> exits;  // a subsurface chord's hits
  for (int depth = 1;; ++depth) {
    ++counters->rays;
    std::optional<SurfaceHit> hit = scene_.Intersect(ray);
    if (!hit) {
      for (const Light* light : scene_.infinite_lights()) {
        Color Le = light->Background(ray.d);
        if (Le.IsBlack() || (all_delta && !s_.direct_emission)) continue;
        float w = 1;
        if (!specular) {
          float light_pdf = scene_.LightPmf(light) * light->PdfBackground(ray.d);
          w = PowerHeuristic(bsdf_pdf, light_pdf);
        }
        L += beta * Le * w;
      }
      break;
    }
    Vec3 wo_world = -ray.d;
    if (hit->light) {
      Color Le = hit->light->Emitted(*hit, wo_world);
      if (!Le.IsBlack() && !(all_delta && !s_.direct_emission)) {
        float w = 1;
        if (!specular) {
          float light_pdf = scene_.LightPmf(hit->light) * hit->light->PdfLi(prev_p, *hit);
          w = PowerHeuristic(bsdf_pdf, light_pdf);
        }
        L += beta * Le * w;
      }
    }
    if (s_.max_depth >= 0 && depth >= s_.max_depth) break;
    const Bsdf* bsdf = hit->bsdf;
    hit->FaceFrameTo(wo_world);
    const Frame& frame = hit->frame;
    Vec3 wo = frame.ToLocal(wo_world);
    // Shading normals must not let light through the geometric surface:
    // directions are valid only where both normals agree on the side.
    if (Dot(wo_world, hit->ng) * wo.z <= 0) break;
    BsdfContext ctx{hit->uv, Transport::kRadiance, hit->uv_width};

    std::optional<BsdfSample> bs;
    if (const SubsurfaceMaterial* ss = AsSubsurface(bsdf)) {
      // The boundary reflects with F_r; otherwise the path enters and
      // leaves at an exit, the next vertex, where it goes on as from a
      // surface with the exit's BSDF.
      float fr = ss->Reflectance(wo.z);
      if (sampler.Next1D() < fr) {
        bs = BsdfSample{Vec3(-wo.x, -wo.y, wo.z), Color(1.f), 1, true};
      } else {
        std::optional<SubsurfaceExitSample> exit =
            SampleSubsurfaceExit(scene_, *hit, wo_world, *ss, sampler, &exits);
        if (!exit) break;
        beta *= ss->EntryWeight(ctx) * exit->weight;
        *hit = exit->hit;
        bsdf = hit->bsdf;
        wo = Vec3(0, 0, 1);
        ctx = BsdfContext{hit->uv, Transport::kRadiance, hit->uv_width};
        if (++depth, s_.max_depth >= 0 && depth >= s_.max_depth) break;
      }
    }

    // Next-event estimation: one light chosen by power.
    float u_light = sampler.Next1D();
    Vec2 u_point = sampler.Next2D();
    if (!bs && bsdf->HasNonDelta() && (s_.max_depth < 0 || depth + 1 <= s_.max_depth)) {
      float pmf;
      if (const Light* light = scene_.SampleLight(u_light, &pmf)) {
        LightSample ls = light->SampleLi(hit->p, u_point);
        Vec3 wi = frame.ToLocal(ls.wi);
        if (ls.pdf > 0 && !ls.radiance.IsBlack() && Dot(ls.wi, hit->ng) * wi.z > 0) {
          Color f = bsdf->Eval(wo, wi, ctx);
          if (!f.IsBlack()) {
            ++counters->shadow_rays;
            if (!scene_.Occluded(hit->SpawnRayTo(ls.p))) {
              float w = ls.delta ? 1.f : PowerHeuristic(pmf * ls.pdf, bsdf->Pdf(wo, wi, ctx));
              L += beta * f * ls.radiance * (w / (pmf * ls.pdf));
            }
          }
        }
      }
    }

    // Continue the path by sampling the BSDF.
    float u_lobe = sampler.Next1D();
    Vec2 u_dir = sampler.Next2D();
    if (!bs) bs = bsdf->Sample(wo, u_lobe, u_dir, ctx);
    if (!bs) break;
    Vec3 wi_world = frame.ToWorld(bs->wi);
    if (Dot(wi_world, hit->ng) * bs->wi.z <= 0) break;
    beta *= bs->weight;
    specular = bs->delta;
    all_delta = all_delta && bs->delta;
    bsdf_pdf = bs->pdf;
    prev_p = hit->p;
    eta_scale *= bs->eta * bs->eta;
    if (beta.IsBlack()) break;
    if (depth >= s_.rr_depth) {
      float q = std::min(beta.Max() * eta_scale, 0.95f);
      if (sampler.Next1D() >= q) break;
      beta *= 1 / q;
    }
    ray = hit->SpawnRay(wi_world);
  }
  return L;
}

}  // namespace bdlc
