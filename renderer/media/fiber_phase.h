// The Gaussian fiber microflake phase function (Zhao et al. 2011, on the
// microflake framework of Jakob et al. 2010; MEDIA.md §3), the paper's
// cloth model and Mitsuba 0.6's `microflake` phase. Specular flakes whose
// normals m cluster about the plane perpendicular to the fiber axis t:
// D(m) = N e^{−(m·t)²/(2γ²)}, N = 1/((2π)^{3/2} γ erf(1/(√2 γ))), γ the
// `stddev`. Their projected area σ(ω) = ∫|ω·m| D(m) dm makes the medium's
// extinction direction-dependent (σ_t = 2ρσ(ω): k = 2, so that isotropic
// flakes give σ_t = ρ, Mitsuba's `sigmaDir`). With h = normalize(wo + wi),
// f(wo, wi) = D(h)/(2σ(wo)), normalised over wi; σ(wo)·f is symmetric.
//
// σ has no closed form: it is tabulated per γ from the exact 1-D integral
// (MEDIA.md §3) at 1024 values of sin θ (θ from the fiber axis), where the
// narrow lobe along the axis is resolved, and read linearly.
#pragma once

#include <vector>

#include "renderer/media/phase_function.h"

namespace bdlc {

class FiberPhase final : public PhaseFunction {
 public:
  // γ in [kMinStddev, 4] (the scene loader checks it).
  static constexpr float kMinStddev = 0.005f;
  explicit FiberPhase(float stddev);

  float stddev() const { return gamma_; }
  float N() const { return n_; }
  // The flakes' normal density at m·t = c.
  float D(float c) const;
  // Projected area σ at |ω·t| = abs_cos: from the table, and exactly (the
  // 1-D integral; for tests and the table itself).
  float Sigma(float abs_cos) const;
  double SigmaExact(double abs_cos) const;
  // Its extremes: along t (smallest) and perpendicular to it (largest);
  // σ is non-increasing in |ω·t|.
  float SigmaAlong() const { return table_.front(); }
  float SigmaAcross() const { return table_.back(); }

  float Eval(const Vec3& wo, const Vec3& wi, const PhaseContext& ctx) const override;
  float Pdf(const Vec3& wo, const Vec3& wi, const PhaseContext& ctx) const override {
    return Eval(wo, wi, ctx);
  }
  // Draws m ~ D and keeps it with probability |wo·m| (on average 1/σ(wo)
  // draws), then reflects wo about it: the pdf is exactly f. The draws
  // beyond the first come from a generator seeded by u, so the result is
  // a function of (wo, u, ctx) alone.
  std::optional<PhaseSample> Sample(const Vec3& wo, Vec2 u, const PhaseContext& ctx) const override;
  float MaxEval() const override;
  float MaxEvalOverCone(const Vec3& fixed, const Cone& cone, const PhaseContext& ctx) const override;

 private:
  float gamma_, n_;
  std::vector<float> table_;  // σ at sin θ = i / (size − 1), θ from the axis
};

}  // namespace bdlc
