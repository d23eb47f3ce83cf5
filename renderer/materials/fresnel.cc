#include "renderer/materials/fresnel.h"

#include <cmath>

namespace bdlc {

float FresnelDielectric(float cos_i, float eta, float* cos_t) {
  if (eta == 1) {
    if (cos_t) *cos_t = -cos_i;
    return 0;
  }
  // Relative index seen from the incident side.
  float scale = cos_i > 0 ? 1 / eta : eta;
  float cos_t2 = 1 - (1 - cos_i * cos_i) * scale * scale;
  if (cos_t2 <= 0) {
    if (cos_t) *cos_t = 0;
    return 1;
  }
  float ci = std::abs(cos_i);
  float ct = std::sqrt(cos_t2);
  float rs = (ci - eta * ct) / (ci + eta * ct);
  float rp = (eta * ci - ct) / (eta * ci + ct);
  if (cos_i < 0) {
    // Inside: the roles of the two media swap.
    rs = (ci - ct / eta) / (ci + ct / eta);
    rp = (ci / eta - ct) / (ci / eta + ct);
  }
  if (cos_t) *cos_t = cos_i > 0 ? -ct : ct;
  return std::min(1.f, 0.5f * (rs * rs + rp * rp));
}

namespace {
float FresnelConductor1(float cos_i, float eta, float k) {
  // Exact expression for unpolarised light (e.g. pbrt-v3 FrConductor, after
  // Born & Wolf), evaluated in a form that is finite for k = 0 and cos_i = 0.
  float c2 = cos_i * cos_i, s2 = 1 - c2;
  float eta2 = eta * eta, k2 = k * k;
  float t0 = eta2 - k2 - s2;
  float a2b2 = std::sqrt(std::max(0.f, t0 * t0 + 4 * eta2 * k2));
  float a = SafeSqrt(0.5f * (a2b2 + t0));
  float t1 = a2b2 + c2, t2 = 2 * cos_i * a;
  float rs = t1 + t2 > 0 ? (t1 - t2) / (t1 + t2) : 1.f;
  float t3 = c2 * a2b2 + s2 * s2, t4 = t2 * s2;
  float rp = t3 + t4 > 0 ? rs * (t3 - t4) / (t3 + t4) : 1.f;
  return std::clamp(0.5f * (rp + rs), 0.f, 1.f);
}
}  // namespace

Color FresnelConductor(float cos_i, const Color& eta, const Color& k) {
  cos_i = std::clamp(cos_i, 0.f, 1.f);
  return Color(FresnelConductor1(cos_i, eta.r, k.r), FresnelConductor1(cos_i, eta.g, k.g),
               FresnelConductor1(cos_i, eta.b, k.b));
}

float FresnelDiffuseReflectance(float eta) {
  // Midpoint rule in μ; F is smooth except at the critical angle, where 4096
  // steps keep the error below 1e-4.
  constexpr int kSteps = 4096;
  double sum = 0;
  for (int i = 0; i < kSteps; ++i) {
    float mu = (i + 0.5f) / kSteps;
    sum += FresnelDielectric(mu, eta) * mu;
  }
  return float(2 * sum / kSteps);
}

}  // namespace bdlc
