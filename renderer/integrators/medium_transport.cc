#include "renderer/integrators/medium_transport.h"

namespace bdlc {

Color TransmittanceAlong(const Scene& scene, Ray ray, const Vec3& target, int medium,
                         bool to_infinity, Sampler& sampler, RenderCounters* counters) {
  Color tr(1);
  const Vec3 d = ray.d;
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

}  // namespace bdlc
