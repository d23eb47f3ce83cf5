#include "renderer/media/fiber_phase.h"

#include <algorithm>
#include <cmath>

#include <pcg_random.hpp>

#include "renderer/core/frame.h"
#include "renderer/core/math.h"

namespace bdlc {
namespace {

constexpr int kTableSize = 1024;

// ∫₀^{2π} |a cos φ + b| dφ for a ≥ 0.
double RingIntegral(double a, double b) {
  b = std::abs(b);
  if (a <= b) return 2 * M_PI * b;
  return 4 * std::sqrt(a * a - b * b) + 4 * b * std::acos(-b / a) - 2 * M_PI * b;
}

// erf⁻¹ in double: Winitzki's approximation refined by Newton's method.
double ErfInv(double y) {
  if (y <= -1) return -INFINITY;
  if (y >= 1) return INFINITY;
  const double a = 0.147, w = std::log((1 - y) * (1 + y)), t = 2 / (M_PI * a) + w / 2;
  double x = std::copysign(std::sqrt(std::sqrt(t * t - w / a) - t), y);
  for (int i = 0; i < 3; ++i) {
    double err = std::erf(x) - y;
    x -= err / (2 / std::sqrt(M_PI) * std::exp(-x * x));
  }
  return x;
}

}  // namespace

FiberPhase::FiberPhase(float stddev) : gamma_(stddev) {
  double g = gamma_;
  n_ = float(1 / (std::pow(2 * M_PI, 1.5) * g * std::erf(1 / (std::sqrt(2.0) * g))));
  table_.resize(kTableSize);
  for (int i = 0; i < kTableSize; ++i) {
    double s = double(i) / (kTableSize - 1);
    table_[i] = float(SigmaExact(std::sqrt(std::max(0.0, 1 - s * s))));
  }
}

float FiberPhase::D(float c) const { return n_ * std::exp(-c * c / (2 * gamma_ * gamma_)); }

double FiberPhase::SigmaExact(double abs_cos) const {
  // σ(θ) = ∫_{−1}^{1} N e^{−u²/(2γ²)} I(sin θ √(1 − u²), u cos θ) du with u =
  // m·t; even in u. Simpson over [0, L], L where the Gaussian is gone.
  double c = std::clamp(abs_cos, 0.0, 1.0), s = std::sqrt(1 - c * c), g = gamma_;
  double L = std::min(1.0, 12 * g);
  const int n = 4096;
  double h = L / n, sum = 0;
  for (int k = 0; k <= n; ++k) {
    double u = k * h;
    double f = std::exp(-u * u / (2 * g * g)) * RingIntegral(s * std::sqrt(1 - u * u), u * c);
    sum += f * (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2));
  }
  return 2 * n_ * sum * h / 3;
}

float FiberPhase::Sigma(float abs_cos) const {
  float s = std::sqrt(std::max(0.f, 1 - abs_cos * abs_cos)) * (kTableSize - 1);
  int i = std::min(int(s), kTableSize - 2);
  float f = s - i;
  return table_[i] * (1 - f) + table_[i + 1] * f;
}

float FiberPhase::Eval(const Vec3& wo, const Vec3& wi, const PhaseContext& ctx) const {
  if (LengthSquared(ctx.fiber) == 0) return 0;
  Vec3 h = wo + wi;
  float len = Length(h);
  if (!(len > 0)) return 0;
  return D(Dot(h, ctx.fiber) / len) / (2 * Sigma(std::abs(Dot(wo, ctx.fiber))));
}

std::optional<PhaseSample> FiberPhase::Sample(const Vec3& wo, Vec2 u, const PhaseContext& ctx) const {
  if (LengthSquared(ctx.fiber) == 0) return std::nullopt;
  const Frame frame = Frame::FromNormal(ctx.fiber);
  const double g = gamma_, scale = std::erf(1 / (std::sqrt(2.0) * g));
  pcg32 more((uint64_t(FloatAsBits(u.x)) << 32) | FloatAsBits(u.y));
  auto next = [&more] { return float(more() >> 8) * 0x1p-24f; };
  Vec2 v = u;
  // Expected draws 1/σ(wo) ≤ 1/σ(t) (12.5 at γ = 0.1, 125 at γ = 0.01).
  for (int attempt = 0; attempt < 100000; ++attempt) {
    float c = float(std::clamp(std::sqrt(2.0) * g * ErfInv((2.0 * v.x - 1) * scale), -1.0, 1.0));
    float r = SafeSqrt(1 - c * c), phi = 2 * kPi * v.y;
    Vec3 m = frame.ToWorld({r * std::cos(phi), r * std::sin(phi), c});
    float cos_om = Dot(wo, m);
    if (next() < std::abs(cos_om)) {
      Vec3 wi = Normalize(m * (2 * cos_om) - wo);
      float pdf = Eval(wo, wi, ctx);
      if (!(pdf > 0) || !std::isfinite(pdf)) return std::nullopt;
      return PhaseSample{wi, pdf, 1.f};
    }
    v = Vec2(next(), next());
  }
  return std::nullopt;
}

float FiberPhase::MaxEval() const { return n_ / (2 * Sigma(1)) * (1 + 1e-3f); }

float FiberPhase::MaxEvalOverCone(const Vec3& fixed, const Cone& cone, const PhaseContext& ctx) const {
  if (LengthSquared(ctx.fiber) == 0) return 0;
  // Over the cone the half vectors stay in a cone about normalize(fixed +
  // axis) (core/cone.h); D(h) is largest where h is nearest the plane
  // perpendicular to t. The margin covers the table's interpolation.
  float at_fixed = 1 / (2 * Sigma(std::abs(Dot(fixed, ctx.fiber)))) * (1 + 1e-3f);
  Cone h;
  if (!HalfVectorCone(fixed, cone, &h)) return n_ * at_fixed;
  float to_axis = AngleBetween(h.axis, ctx.fiber);
  float elevation = std::abs(kPi / 2 - to_axis);  // of h above that plane
  float lowest = std::max(0.f, elevation - h.Half());
  return D(std::sin(lowest)) * at_fixed;
}

}  // namespace bdlc
