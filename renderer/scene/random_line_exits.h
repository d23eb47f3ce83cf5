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

#include <optional>

#include "renderer/core/rng.h"
#include "renderer/geometry/surface_hit.h"
#include "renderer/scene/scene.h"
#include "renderer/subsurface/random_line.h"
#include "renderer/subsurface/subsurface_material.h"

namespace bdlc {

// Appends to `exits` the chord's hits on shape `shape`, in order along it,
// at most `max_hits` (a closed mesh gives a chord an even count, usually 0
// or 2; the cap only bounds the walk through degenerate geometry).
void ChordExits(const Scene& scene, uint32_t shape, const Chord& chord, std::vector<SurfaceHit>* exits,
                int max_hits = 64);

// An exit of a subsurface segment and its weight per channel: with `n`
// exits on the chord and one of them taken uniformly, n · g(d) / p(d), p
// the hit density of the chord's radius (DiffusionProfile::HitDensity), so
// that E[weight · f(exit)] = ∫ g(|x − entry|) f(x) dA over the entry's shape.
struct SubsurfaceExitSample {
  // Its BSDF is the material's exit(), and its frame and ng face the side
  // the path leaves on: the side of the shape's orientation the path
  // entered from, so that a closed surface is left outward.
  SurfaceHit hit;
  Color weight;
};

// Samples an exit for a path that reached `entry` (on a subsurface
// material `m`) arriving from direction `wo` (world, pointing away); nullopt
// when the chord finds none. `scratch` holds the chord's hits.
std::optional<SubsurfaceExitSample> SampleSubsurfaceExit(const Scene& scene, const SurfaceHit& entry,
                                                         const Vec3& wo, const SubsurfaceMaterial& m,
                                                         Sampler& sampler, std::vector<SurfaceHit>* scratch);

}  // namespace bdlc
