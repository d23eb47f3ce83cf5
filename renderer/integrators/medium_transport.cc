#include "renderer/integrators/medium_transport.h"

namespace bdlc {

Color TransmittanceAlong(const Scene& scene, const Vec3& origin, const Vec3& target, int medium,
                         bool to_infinity, Sampler& sampler, RenderCounters* counters) {
  Color tr(1);
  Vec3 o = origin;
  const Vec3 full = target - origin;
  const float full_length = Length(full);
  if (!(full_length > 0)) return tr;
  const Vec3 d = full / full_length;
  // Boundaries crossed: a closed scene cannot need more; a runaway loop
  // (a degenerate mesh) is cut off as blocked.
  for (int crossing = 0; crossing < 1024; ++crossing) {
    float remaining = to_infinity ? kInfinity : Dot(target - o, d) * (1 - 1e-4f);
    if (!(remaining > 0)) return tr;
    Ray ray{o, d, 0, remaining};
    ++counters->shadow_rays;
    std::optional<SurfaceHit> hit = scene.Intersect(ray);
    float piece = hit ? hit->t : remaining;
    if (const Medium* m = scene.medium(medium)) tr *= m->Transmittance(o, d, piece, sampler);
    if (!hit) return tr;
    if (hit->bsdf) return Color(0);
    if (!MediumConsistent(scene, *hit, d, medium)) {
      ++counters->medium_inconsistencies;
      return Color(0);
    }
    if (tr.IsBlack()) return tr;
    medium = MediumAfter(scene, *hit, d, medium);
    o = hit->SpawnOrigin(d);
  }
  return Color(0);
}

}  // namespace bdlc
