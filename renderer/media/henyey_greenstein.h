// The Henyey–Greenstein phase function (MEDIA.md §3; Mitsuba 0.6 and 3
// `hg`): f(wo, wi) = (1 − g²) / (4π (1 + g² + 2g wo·wi)^{3/2}), both
// directions outward. g > 0 scatters forward (the peak is at wi = −wo) and
// E[cos θs] = g. Sampled exactly, so every sample's weight is 1.
#pragma once

#include "renderer/media/phase_function.h"

namespace bdlc {

class HenyeyGreenstein final : public PhaseFunction {
 public:
  // |g| < 1 (the caller rejects other values with the scene's file and line).
  explicit HenyeyGreenstein(float g);

  float g() const { return g_; }

  float Eval(const Vec3& wo, const Vec3& wi) const;
  float Eval(const Vec3& wo, const Vec3& wi, const PhaseContext&) const override {
    return Eval(wo, wi);
  }
  float Pdf(const Vec3& wo, const Vec3& wi, const PhaseContext&) const override {
    return Eval(wo, wi);
  }
  std::optional<PhaseSample> Sample(const Vec3& wo, Vec2 u, const PhaseContext&) const override;
  float MaxEval() const override;
  float MaxEvalOverCone(const Vec3& fixed, const Cone& cone, const PhaseContext&) const override;

 private:
  // f as a function of x = 1 − cos θ, θ the angle from the peak direction
  // (−sign(g)·wo): decreasing in θ. Callers compute x without forming
  // 1 − cos in floating point, which loses the sharp lobes of |g| → 1.
  float EvalFromPeakDistance(float x) const;

  float g_;
};

}  // namespace bdlc
