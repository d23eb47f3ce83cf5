// Uniform random lines through a sphere (ALGORITHM.md §6): two uniform
// points on the sphere of radius r around the entry point. Their chord
// meets every surface inside the sphere with an expected 1 / (2π r²) hits
// per unit area, whatever the surface's shape or orientation (a plane
// through the centre: the points lie on opposite sides with probability ½,
// and the hit is then uniform over the disk of area π r²). With r drawn
// from a profile's p_r, the expected density of hits at distance d from
// the centre is g(d) / 2 (DiffusionProfile). Every hit of the chord
// counts: picking one without multiplying by their number is biased.
#pragma once

#include "renderer/core/vec.h"
#include "renderer/sampling/warp.h"

namespace bdlc {

struct Chord {
  Vec3 from, to;
};

inline Chord SampleChord(const Vec3& center, float radius, Vec2 u0, Vec2 u1) {
  return {center + SquareToUniformSphere(u0) * radius, center + SquareToUniformSphere(u1) * radius};
}

// Expected hits per unit area of a chord of a sphere of radius r.
inline float ChordHitDensity(float radius) { return 1 / (2 * kPi * radius * radius); }

}  // namespace bdlc
