// The phase-function interface.
//
// Contract, once for every phase function (MEDIA.md §3):
// - Both directions are unit vectors in world space pointing away from the
//   scattering point: `wo` toward the camera side (where the light goes on
//   to), `wi` toward the light side. Light arrives travelling along −wi and
//   leaves along wo, so the scattering angle θs has cos θs = −wi·wo.
// - Eval(wo, wi) is f_p in 1/sr, normalised over wi (∫ f_p dwi = 1). It has
//   no cosine and no σ_s; the medium supplies σ_s(wo). σ_s(wo)·f_p(wo, wi)
//   is symmetric in (wo, wi) for every model; f_p itself is for isotropic
//   and HG, not for microflakes, whose σ depends on direction.
// - Sample(wo, u) draws wi with density Pdf(wo, wi) and returns the weight
//   Eval / Pdf (1 for phase functions sampled exactly). nullopt when no
//   direction carries energy.
// - MaxEval() bounds Eval over both arguments and every context;
//   MaxEvalOverCone(fixed, cone) bounds Eval(fixed, w) over every w of the
//   cone. Both are upper bounds, never estimates: lightcuts rely on it.
// - The context carries what the function depends on at its point (a
//   microflake medium's fiber axis or SGGX matrix), looked up by the medium.
#pragma once

#include <optional>

#include "renderer/core/cone.h"
#include "renderer/core/vec.h"

namespace bdlc {

struct PhaseContext {
  Vec3 fiber;  // unit fiber axis (Gaussian fiber media); zero where there is none
  // The SGGX matrix S (xx, yy, zz, xy, xz, yz) at the point (SGGX media).
  float sggx[6] = {1, 1, 1, 0, 0, 0};
};

struct PhaseSample {
  Vec3 wi;
  float pdf = 0;
  float weight = 0;  // Eval / pdf
};

class PhaseFunction {
 public:
  virtual ~PhaseFunction() = default;

  virtual float Eval(const Vec3& wo, const Vec3& wi, const PhaseContext& ctx) const = 0;
  virtual float Pdf(const Vec3& wo, const Vec3& wi, const PhaseContext& ctx) const = 0;
  virtual std::optional<PhaseSample> Sample(const Vec3& wo, Vec2 u, const PhaseContext& ctx) const = 0;

  virtual float MaxEval() const = 0;
  virtual float MaxEvalOverCone(const Vec3& fixed, const Cone& cone, const PhaseContext& ctx) const = 0;
};

}  // namespace bdlc
