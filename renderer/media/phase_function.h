// The phase-function interface.
//
// Contract, once for every phase function (MEDIA.md §3):
// - Both directions are unit vectors in world space pointing away from the
//   scattering point: `wo` toward the camera side (where the light goes on
//   to), `wi` toward the light side. Light arrives travelling along −wi and
//   leaves along wo, so the scattering angle θs has cos θs = −wi·wo.
// - Eval(wo, wi) is f_p in 1/sr, normalised over either argument
//   (∫ f_p dwi = 1), and symmetric: Eval(wo, wi) = Eval(wi, wo). It has no
//   cosine and no σ_s; the medium supplies σ_s.
// - Sample(wo, u) draws wi with density Pdf(wo, wi) and returns the weight
//   Eval / Pdf (1 for phase functions sampled exactly). nullopt when no
//   direction carries energy.
// - MaxEval() bounds Eval over both arguments; MaxEvalOverCone bounds it
//   over every direction of the cone with the other direction fixed. Both
//   are upper bounds, never estimates: lightcuts' bounds rely on it.
#pragma once

#include <optional>

#include "renderer/core/cone.h"
#include "renderer/core/vec.h"

namespace bdlc {

struct PhaseSample {
  Vec3 wi;
  float pdf = 0;
  float weight = 0;  // Eval / pdf
};

class PhaseFunction {
 public:
  virtual ~PhaseFunction() = default;

  virtual float Eval(const Vec3& wo, const Vec3& wi) const = 0;
  virtual float Pdf(const Vec3& wo, const Vec3& wi) const = 0;
  virtual std::optional<PhaseSample> Sample(const Vec3& wo, Vec2 u) const = 0;

  virtual float MaxEval() const = 0;
  // Upper bound of Eval(fixed, w) (equally Eval(w, fixed)) for every w in `cone`.
  virtual float MaxEvalOverCone(const Vec3& fixed, const Cone& cone) const = 0;
};

}  // namespace bdlc
