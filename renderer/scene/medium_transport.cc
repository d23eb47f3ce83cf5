#include "renderer/scene/medium_transport.h"

namespace bdlc {

MediumStep AdvanceThroughMedia(const Scene& scene, Ray* ray, int* medium, Color* beta,
                               Sampler& sampler, RenderCounters* counters) {
  MediumStep step;
  for (int crossings = 0; crossings < 4096; ++crossings) {
    ++counters->rays;
    std::optional<SurfaceHit> hit = scene.Intersect(*ray);
    step.d = Normalize(ray->d);
    if (const Medium* m = scene.medium(*medium)) {
      step.flight = m->SampleDistance(ray->o, step.d, hit ? hit->t : kInfinity, sampler);
      *beta *= step.flight.weight;
      if (beta->IsBlack()) return step;
      if (step.flight.scattered) {
        step.kind = MediumStep::Kind::kMedium;
        step.hit.p = ray->o + step.d * step.flight.t;
        step.first_piece = crossings == 0;
        step.piece_length = hit ? hit->t : kInfinity;
        return step;
      }
    }
    if (!hit) {
      step.kind = MediumStep::Kind::kEscaped;
      return step;
    }
    if (!MediumConsistent(scene, *hit, step.d, *medium)) {
      ++counters->medium_inconsistencies;
      return step;
    }
    if (hit->bsdf) {
      step.kind = MediumStep::Kind::kSurface;
      step.hit = *hit;
      return step;
    }
    *medium = MediumAfter(scene, *hit, step.d, *medium);
    *ray = MediumRay(*hit, step.d);
  }
  return step;
}

Color TransmittanceAlong(const Scene& scene, Ray ray, const Vec3& target, int medium,
                         bool to_infinity, Sampler& sampler, RenderCounters* counters) {
  Color tr(1);
  const Vec3 d = ray.d;
  if (!scene.medium_boundaries()) {
    // One medium all the way: a visibility test, then its transmittance.
    float remaining = to_infinity ? kInfinity : Dot(target - ray.o, d) * (1 - 1e-4f);
    if (!(remaining > ray.tmin)) return tr;
    ray.tmax = remaining;
    ++counters->shadow_rays;
    if (scene.Occluded(ray)) return Color(0);
    const Medium* m = scene.medium(medium);
    return m ? m->Transmittance(ray.o, d, remaining, sampler) : tr;
  }
  // Boundaries crossed: a closed scene cannot need more; a runaway loop
  // (a degenerate mesh) is cut off as blocked.
  for (int crossing = 0; crossing < 1024; ++crossing) {
    float remaining = to_infinity ? kInfinity : Dot(target - ray.o, d) * (1 - 1e-4f);
    if (!(remaining > ray.tmin)) return tr;
    ray.tmax = remaining;
    ++counters->shadow_rays;
    std::optional<SurfaceHit> hit = scene.Intersect(ray);
    float piece = hit ? hit->t : remaining;
    if (const Medium* m = scene.medium(medium)) tr *= m->Transmittance(ray.o, d, piece, sampler);
    if (!hit) return tr;
    if (hit->bsdf) return Color(0);
    if (!MediumConsistent(scene, *hit, d, medium)) {
      ++counters->medium_inconsistencies;
      return Color(0);
    }
    if (tr.IsBlack()) return tr;
    medium = MediumAfter(scene, *hit, d, medium);
    ray = MediumRay(*hit, d);
  }
  return Color(0);
}

float WeightTransmittanceBetween(const Scene& scene, const Vec3& a, const Vec3& b, int medium,
                                 bool to_infinity) {
  if (!scene.media_attenuate_weights()) return 1;  // grids only: every piece counts 1
  Vec3 d = b;
  float length = kInfinity;
  if (!to_infinity) {
    d = b - a;
    length = Length(d);
    if (!(length > 0)) return 1;
    d = d / length;
  }
  // The endpoints' own surfaces are not crossings: the segment's ends are
  // trimmed by a fraction of its length (of the scene's size to infinity).
  float trim = 1e-4f * (to_infinity ? Length(scene.bounds().Diagonal()) : length);
  if (!scene.medium_boundaries()) {
    // One medium all the way.
    const Medium* m = scene.medium(medium);
    if (!m) return 1;
    if (!(length < kInfinity)) return m->AttenuatesWeights() ? 0.f : 1.f;
    return m->WeightTransmittance(a, d, length).Luminance();
  }
  Color tau(1);
  float t0 = 0;
  Ray ray{a, d, trim, to_infinity ? kInfinity : length - trim};
  for (int crossing = 0; crossing < 1024 && ray.tmin < ray.tmax; ++crossing) {
    std::optional<SurfaceHit> hit = scene.Intersect(ray);
    float t1 = hit ? hit->t : length;
    if (const Medium* m = scene.medium(medium)) {
      if (!(t1 < kInfinity)) return m->AttenuatesWeights() ? 0.f : 1.f;  // a medium to infinity
      tau *= m->WeightTransmittance(a + d * t0, d, t1 - t0);
    }
    if (!hit) break;
    const Shape& s = scene.shapes()[hit->shape];
    if (s.IsMediumTransition()) medium = s.MediumToward(d, hit->ng);
    t0 = t1;
    ray.tmin = t1 + trim;
  }
  return tau.Luminance();
}

}  // namespace bdlc
