#include "renderer/scene/random_line_exits.h"

#include <algorithm>

namespace bdlc {

void ChordExits(const Scene& scene, uint32_t shape, const Chord& chord, std::vector<SurfaceHit>* exits,
                int max_hits) {
  Vec3 d = chord.to - chord.from;
  float d2 = Dot(d, d);
  if (!(d2 > 0)) return;
  // d unnormalised: t runs from 0 at `from` to 1 at `to`.
  Ray ray{chord.from, d, 0, 1};
  // Each step passes one surface; the walk ends past `to`, or after as many
  // steps as a pathological stack of coplanar faces could take.
  for (int step = 0, found = 0; step < 4 * max_hits && found < max_hits; ++step) {
    std::optional<SurfaceHit> hit = scene.Intersect(ray);
    if (!hit) return;
    if (hit->shape == shape) {
      exits->push_back(*hit);
      ++found;
    }
    Vec3 o = hit->SpawnOrigin(d);
    float rest = Dot(chord.to - o, d) / d2;
    if (!(rest > 0)) return;
    ray = Ray{o, d, 0, rest};
  }
}

std::optional<SubsurfaceExitSample> SampleSubsurfaceExit(const Scene& scene, const SurfaceHit& entry,
                                                         const Vec3& wo, const SubsurfaceMaterial& m,
                                                         Sampler& sampler, std::vector<SurfaceHit>* scratch) {
  const DiffusionProfile& profile = m.profile();
  int channel = std::min(int(sampler.Next1D() * 3), 2);
  float u0 = sampler.Next1D(), u1 = sampler.Next1D(), u2 = sampler.Next1D();
  float radius = profile.SampleRadius(channel, u0, u1, u2);
  Vec2 a = sampler.Next2D(), b = sampler.Next2D();
  float u_pick = sampler.Next1D();
  if (!(radius > 0) || !std::isfinite(radius)) return std::nullopt;
  scratch->clear();
  ChordExits(scene, entry.shape, SampleChord(entry.p, radius, a, b), scratch);
  if (scratch->empty()) return std::nullopt;
  size_t n = scratch->size();
  SubsurfaceExitSample out{(*scratch)[std::min(size_t(u_pick * n), n - 1)], {}};
  float d = Length(out.hit.p - entry.p);
  float density = profile.HitDensity(d);
  if (!(density > 0)) return std::nullopt;
  out.weight = profile.Eval(d) * (float(n) / density);
  if (!out.weight.IsFinite()) return std::nullopt;
  SurfaceHit& h = out.hit;
  if (Dot(wo, entry.ng) < 0) {
    auto flip = [](Frame& f) { f = Frame(f.s, -f.t, -f.n); };
    h.ng = -h.ng;
    flip(h.frame);
    flip(h.unperturbed);
  }
  h.bsdf = &m.exit();
  return out;
}

}  // namespace bdlc
