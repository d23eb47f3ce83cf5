// The isotropic phase function: every direction alike, f_p = 1/(4π).
#pragma once

#include "renderer/core/math.h"
#include "renderer/media/phase_function.h"
#include "renderer/sampling/warp.h"

namespace bdlc {

class IsotropicPhase final : public PhaseFunction {
 public:
  float Eval(const Vec3&, const Vec3&, const PhaseContext&) const override { return kInv4Pi; }
  float Pdf(const Vec3&, const Vec3&, const PhaseContext&) const override { return kInv4Pi; }
  std::optional<PhaseSample> Sample(const Vec3&, Vec2 u, const PhaseContext&) const override {
    return PhaseSample{SquareToUniformSphere(u), kInv4Pi, 1.f};
  }
  float MaxEval() const override { return kInv4Pi; }
  float MaxEvalOverCone(const Vec3&, const Cone&, const PhaseContext&) const override {
    return kInv4Pi;
  }
};

}  // namespace bdlc
