// The SGGX microflake phase function (Heitz, Dupuy, Crassin and Dachsbacher
// 2015; Mitsuba 3's `sggx`; MEDIA.md §3): specular flakes whose normal
// distribution is given by a symmetric positive definite 3×3 matrix S per
// point, D(m) = 1/(π √|S| (mᵀS⁻¹m)²), with projected area
// σ(ω) = √(ωᵀSω) (so σ_t = ρσ(ω), as Mitsuba 3 has it), and
// f(wo, wi) = D(h)/(4σ(wo)), h = normalize(wo + wi), normalised over wi.
// Sampled exactly by the distribution of visible normals (no rejection).
// S = I is isotropic; a fiber along t: S = r² t tᵀ + (I − t tᵀ).
#pragma once

#include "renderer/media/phase_function.h"

namespace bdlc {

class SggxPhase final : public PhaseFunction {
 public:
  // σ(ω) = √(ωᵀSω) for S as (xx, yy, zz, xy, xz, yz).
  static float ProjectedArea(const float* s, const Vec3& w);
  static float D(const float* s, const Vec3& m);
  // An upper bound of S's largest eigenvalue (the smaller of its trace and
  // its largest Gershgorin row sum).
  static float MaxEigenvalueBound(const float* s);
  // S for a fiber along the unit t of roughness r, or a surface-like
  // distribution about the unit normal n of roughness r.
  static void Fiber(const Vec3& t, float r, float* s);
  static void Surface(const Vec3& n, float r, float* s);

  float Eval(const Vec3& wo, const Vec3& wi, const PhaseContext& ctx) const override;
  float Pdf(const Vec3& wo, const Vec3& wi, const PhaseContext& ctx) const override {
    return Eval(wo, wi, ctx);
  }
  std::optional<PhaseSample> Sample(const Vec3& wo, Vec2 u, const PhaseContext& ctx) const override;
  // Unbounded over every S a medium may hold: infinity (the medium knows its range).
  float MaxEval() const override;
  // D ≤ λ_max²/(π √|S|) at the context's S, over σ(fixed).
  float MaxEvalOverCone(const Vec3& fixed, const Cone& cone, const PhaseContext& ctx) const override;
};

}  // namespace bdlc
