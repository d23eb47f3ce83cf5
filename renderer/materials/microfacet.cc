#include "renderer/materials/microfacet.h"

#include <cmath>

namespace bdlc {

Microfacet::Microfacet(MicrofacetType type, float alpha_u, float alpha_v)
    : type_(type),
      // Below 1e-4 the distributions underflow in float; such surfaces are
      // better described as smooth (conductor, dielectric).
      au_(std::max(alpha_u, 1e-4f)),
      av_(std::max(alpha_v, 1e-4f)) {}

float Microfacet::D(const Vec3& m) const {
  if (m.z <= 0) return 0;
  float cos2 = m.z * m.z;
  float x = m.x / au_, y = m.y / av_;
  if (type_ == MicrofacetType::kBeckmann) {
    // tan²θ projected onto the ellipse, divided form avoids 0/0 at the pole.
    float e = (x * x + y * y) / cos2;
    float d = std::exp(-e) / (kPi * au_ * av_ * cos2 * cos2);
    return std::isfinite(d) ? d : 0.f;
  }
  float t = x * x + y * y + cos2;
  float d = 1 / (kPi * au_ * av_ * t * t);
  return std::isfinite(d) ? d : 0.f;
}

float Microfacet::Lambda(const Vec3& w) const {
  float cos2 = w.z * w.z;
  float sin2 = std::max(0.f, 1 - cos2);
  if (sin2 <= 0) return 0;
  // Roughness along the projected direction of w.
  float alpha2 = (Sqr(w.x * au_) + Sqr(w.y * av_)) / sin2;
  float tan2 = sin2 / cos2;
  if (type_ == MicrofacetType::kGGX) return 0.5f * (-1 + std::sqrt(1 + alpha2 * tan2));
  // Beckmann with the rational approximation of Walter et al. 2007, eq. 27.
  float a = 1 / std::sqrt(alpha2 * tan2);
  if (a >= 1.6f) return 0;
  return (1 - 1.259f * a + 0.396f * a * a) / (3.535f * a + 2.181f * a * a);
}

float Microfacet::G1(const Vec3& w, const Vec3& m) const {
  // A facet is invisible from the side opposite to its macro-surface side.
  if (Dot(w, m) * w.z <= 0) return 0;
  return 1 / (1 + Lambda(w));
}

Vec3 Microfacet::Sample(const Vec3& wo, Vec2 u) const {
  if (type_ == MicrofacetType::kGGX) {
    // Heitz 2018, "Sampling the GGX Distribution of Visible Normals".
    Vec3 vh = Normalize(Vec3(au_ * wo.x, av_ * wo.y, wo.z));
    float len2 = vh.x * vh.x + vh.y * vh.y;
    Vec3 t1 = len2 > 0 ? Vec3(-vh.y, vh.x, 0) / std::sqrt(len2) : Vec3(1, 0, 0);
    Vec3 t2 = Cross(vh, t1);
    float r = std::sqrt(u.x);
    float phi = 2 * kPi * u.y;
    float p1 = r * std::cos(phi), p2 = r * std::sin(phi);
    float s = 0.5f * (1 + vh.z);
    p2 = (1 - s) * SafeSqrt(1 - p1 * p1) + s * p2;
    Vec3 nh = t1 * p1 + t2 * p2 + vh * SafeSqrt(1 - p1 * p1 - p2 * p2);
    return Normalize(Vec3(au_ * nh.x, av_ * nh.y, std::max(1e-7f, nh.z)));
  }
  // Beckmann: sample D(m) cos θm. φ from the anisotropic ellipse, then tan²θ.
  float phi, alpha2;
  if (au_ == av_) {
    phi = 2 * kPi * u.y;
    alpha2 = au_ * au_;
  } else {
    // pbrt-v3's mapping: the marginal of φ for the elliptical distribution.
    phi = std::atan(av_ / au_ * std::tan(2 * kPi * u.y + 0.5f * kPi));
    if (u.y > 0.5f) phi += kPi;
    float c = std::cos(phi), s = std::sin(phi);
    alpha2 = 1 / (c * c / (au_ * au_) + s * s / (av_ * av_));
  }
  float tan2 = -alpha2 * std::log1p(-u.x);
  float cos_theta = 1 / std::sqrt(1 + tan2);
  float sin_theta = std::sqrt(tan2) * cos_theta;  // sqrt(1 - cos²) cancels for sharp lobes
  return Vec3(sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta);
}

float Microfacet::Pdf(const Vec3& wo, const Vec3& m) const {
  if (type_ == MicrofacetType::kGGX) {
    if (wo.z <= 0) return 0;
    return G1(wo, m) * std::max(0.f, Dot(wo, m)) * D(m) / wo.z;
  }
  return D(m) * std::max(0.f, m.z);
}

}  // namespace bdlc

#include "renderer/materials/cone_bound.h"

namespace bdlc {

float MaxDOverCone(const Microfacet& mf, const Cone& normals) {
  // θmin, the smallest angle from the normal to the cone, as its cosine and
  // sine: no trigonometry (this runs for every glossy VPL and map cell).
  float c = 1, s = 0;
  if (GapToCone(normals, Vec3(0, 0, 1), &c, &s)) {
    if (!(c > 0)) return 0;  // θmin ≥ π/2: no normal of the upper hemisphere
    s = std::max(0.f, s);
  }
  float a_max = std::max(mf.alpha_u(), mf.alpha_v());
  float norm = 1 / (kPi * mf.alpha_u() * mf.alpha_v());
  if (mf.type() == MicrofacetType::kBeckmann)
    return norm * MaxGaussianLobeOverCos4FromTan2(Sqr(s / c), a_max);
  // GGX: 1 / (π αu αv cos⁴θ (1 + tan²θ · A)²), A ≥ 1/α_max²: decreasing in
  // θ; cos⁴θ (1 + tan²θ/α²)² = (cos²θ + sin²θ/α²)².
  return norm / Sqr(c * c + s * s / (a_max * a_max));
}

DistributionBound BoundOfD(const Microfacet& mf) {
  float a_max = std::max(mf.alpha_u(), mf.alpha_v());
  float norm = 1 / (kPi * mf.alpha_u() * mf.alpha_v());
  if (mf.type() == MicrofacetType::kBeckmann) {
    // exp(−(x²/αu² + y²/αv²)/cos²θ) / cos⁴θ with the exponent ≥ tan²θ/α_max².
    GaussianLobe g = GaussianOverCos4AsGaussian(a_max);
    return {norm * g.scale, g.rate, LobeShape::kGaussian};
  }
  // GGX: 1 / (cos⁴θ (1 + A tan²θ)²) with A ≥ 1/α_max² and 1/cos⁴θ = (1 + t)²:
  // ≤ ((1 + t)/(1 + t/α_max²))², decreasing for α_max < 1; beyond, at most α_max⁴.
  if (a_max < 1) return {norm, 1 / (a_max * a_max), LobeShape::kRational};
  return {norm * Sqr(Sqr(a_max)), 1, LobeShape::kRational};
}

}  // namespace bdlc
