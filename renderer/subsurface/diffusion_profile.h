// The radial profile g(r) of a subsurface segment (ALGORITHM.md §6b), per
// RGB channel, normalised over the plane: ∫_0^∞ g(r) 2πr dr = 1.
// - exponential (the paper's): g = e^{−r/ℓ} / (2π ℓ²);
// - burley (Christensen & Burley 2015, normalised diffusion):
//   g = (e^{−r/d} + e^{−r/(3d)}) / (8π d r).
// `radius` is ℓ or d. Exit points are found by uniform random lines
// (random_line.h), whose chord radius is drawn from p_r(r) = −π r² g'(r):
// then a surface point at distance r from the entry is hit with expected
// density g(r) / 2 (ALGORITHM.md §6).
#pragma once

#include "renderer/core/vec.h"

namespace bdlc {

enum class ProfileShape { kExponential, kBurley };

class DiffusionProfile {
 public:
  // Every channel's radius positive and finite (the scene loader rejects
  // other values with the file and line).
  DiffusionProfile(ProfileShape shape, const Color& radius);

  ProfileShape shape() const { return shape_; }
  const Color& radius() const { return radius_; }

  // g(r) in channel c. Burley's 1/r is held at its value at r = 10⁻⁶ d
  // below it: a chord through the entry point itself has probability 0,
  // and in floating point it must not give an infinite weight.
  float Eval(float r, int c) const;
  Color Eval(float r) const { return {Eval(r, 0), Eval(r, 1), Eval(r, 2)}; }

  // The chord radius density p_r(r) = −π r² g'(r) of channel c, and a
  // sample of it from three uniforms in [0, 1).
  float RadiusPdf(float r, int c) const;
  float SampleRadius(int c, float u0, float u1, float u2) const;

  // The expected density of random-line hits at distance r when the chord
  // radius is drawn from a uniformly chosen channel's p_r: the mean of the
  // channels' g(r) / 2 (one-sample MIS over channels, as RGB free flight).
  float HitDensity(float r) const;

 private:
  ProfileShape shape_;
  Color radius_;
};

}  // namespace bdlc
