#include "renderer/media/henyey_greenstein.h"

#include <algorithm>
#include <cmath>

#include "renderer/core/frame.h"
#include "renderer/core/math.h"

namespace bdlc {

HenyeyGreenstein::HenyeyGreenstein(float g) : g_(g) {}

float HenyeyGreenstein::EvalFromPeakDistance(float x) const {
  // 1 + g² − 2|g| cos θ written as (1 − |g|)² + 2|g|(1 − cos θ): no
  // cancellation near the peak.
  float a = std::abs(g_);
  float denom = Sqr(1 - a) + 2 * a * std::clamp(x, 0.f, 2.f);
  return (1 - g_ * g_) * kInv4Pi / (denom * std::sqrt(denom));
}

float HenyeyGreenstein::Eval(const Vec3& wo, const Vec3& wi) const {
  // The peak is at wi = −wo (g > 0) or wo (g < 0); for unit vectors
  // 1 − cos of the angle to it is |wi ∓ (−wo)|²/2, exact near the peak.
  Vec3 to_peak = g_ >= 0 ? wi + wo : wi - wo;
  return EvalFromPeakDistance(0.5f * LengthSquared(to_peak));
}

std::optional<PhaseSample> HenyeyGreenstein::Sample(const Vec3& wo, Vec2 u, const PhaseContext&) const {
  // Invert the CDF of μ = cos θs, θs measured from the forward direction
  // −wo, keeping 1 − μ and 1 + μ as products (no cancellation at either
  // end): with q = 1 − g + 2gξ and s = (1 − g²)/q,
  // 1 − μ = (1 − g)(1 − ξ)(s + 1 − g)/q and 1 + μ = (1 + g)ξ(s + 1 + g)/q.
  float one_minus, one_plus;
  if (std::abs(g_) < 1e-3f) {
    one_minus = 2 * (1 - u.x);
    one_plus = 2 * u.x;
  } else {
    float q = 1 - g_ + 2 * g_ * u.x, s = (1 - g_ * g_) / q;
    one_minus = (1 - g_) * (1 - u.x) * (s + 1 - g_) / q;
    one_plus = (1 + g_) * u.x * (s + 1 + g_) / q;
  }
  float mu = std::clamp(one_minus < one_plus ? 1 - one_minus : one_plus - 1, -1.f, 1.f);
  float sin_t = SafeSqrt(one_minus * one_plus), phi = 2 * kPi * u.y;
  Vec3 wi = Frame::FromNormal(-wo).ToWorld({sin_t * std::cos(phi), sin_t * std::sin(phi), mu});
  wi = Normalize(wi);
  float pdf = Eval(wo, wi);
  if (!(pdf > 0) || !std::isfinite(pdf)) return std::nullopt;
  return PhaseSample{wi, pdf, 1.f};
}

float HenyeyGreenstein::MaxEval() const { return EvalFromPeakDistance(0); }

float HenyeyGreenstein::MaxEvalOverCone(const Vec3& fixed, const Cone& cone,
                                         const PhaseContext&) const {
  // f decreases with the angle from the peak, so its maximum over the cone
  // is at the cone's nearest direction to the peak (angle θ − h, clipped at 0).
  Vec3 peak = fixed * -std::copysign(1.f, g_);
  float cos_gap, sin_gap;
  if (!GapToCone(cone, peak, &cos_gap, &sin_gap)) return MaxEval();
  // 1 − cos δ = sin²δ/(1 + cos δ) where that is exact (small gaps).
  float x = cos_gap > 0 ? Sqr(sin_gap) / (1 + cos_gap) : 1 - cos_gap;
  // The margin covers the rounding of Eval's directions against the gap's.
  return std::min(MaxEval(), EvalFromPeakDistance(x) * (1 + 1e-4f));
}

}  // namespace bdlc
