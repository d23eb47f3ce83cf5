// The exit points of a subsurface segment (ALGORITHM.md §6): every hit of
// a random chord (random_line.h) on the entry's own shape. Other shapes do
// not stop the chord — a subsurface segment has no visibility — and every
// hit counts, so with the chord's radius drawn from a profile's p_r the
// expected density of exits at distance d from the entry is g(d) / 2
// (DiffusionProfile::HitDensity), on any surface Embree intersects, with
// no precomputation.
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/geometry/surface_hit.h"
#include "renderer/scene/scene.h"
#include "renderer/subsurface/random_line.h"

namespace bdlc {

// Appends to `exits` the chord's hits on shape `shape`, in order along it,
// at most `max_hits` (a closed mesh gives a chord an even count, usually 0
// or 2; the cap only bounds the walk through degenerate geometry).
void ChordExits(const Scene& scene, uint32_t shape, const Chord& chord, std::vector<SurfaceHit>* exits,
                int max_hits = 64);

}  // namespace bdlc
