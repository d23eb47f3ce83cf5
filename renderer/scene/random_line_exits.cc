#include "renderer/scene/random_line_exits.h"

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

}  // namespace bdlc
