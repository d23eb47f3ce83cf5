#include "renderer/lights/sun_light.h"

#include <cmath>

#include "renderer/core/math.h"
#include "renderer/lights/infinite_emission.h"

namespace bdlc {

SunLight::SunLight(const Vec3& toward_sun, float half_angle, Color radiance)
    : Light(Kind::kInfinite), frame_(Frame::FromNormal(Normalize(toward_sun))), L_(radiance) {
  double s = std::sin(0.5 * double(half_angle));
  one_minus_cos_ = float(2 * s * s);
  chord2_ = 2 * one_minus_cos_;
  solid_angle_ = float(2 * 3.14159265358979323846 * (2 * s * s));
}

// The chord to the sun's centre, not the angle's cosine: near 1, a float
// cosine cannot resolve the disc's rim.
bool SunLight::InDisc(const Vec3& d) const {
  return LengthSquared(Normalize(d) - frame_.n) <= chord2_;
}

Vec3 SunLight::SampleDirection(Vec2 u) const {
  // cos θ = 1 − u (1 − cos θ_s), with sin θ from 1 − cos θ directly.
  float omc = u.x * one_minus_cos_;
  float sin_theta = SafeSqrt(omc * (2 - omc));
  float phi = 2 * kPi * u.y;
  Vec3 local(sin_theta * std::cos(phi), sin_theta * std::sin(phi), 1 - omc);
  return Normalize(frame_.ToWorld(local));
}

LightSample SunLight::SampleLi(const Vec3& ref, Vec2 u) const {
  LightSample ls;
  ls.wi = SampleDirection(u);
  ls.radiance = L_;
  ls.distance = kInfinity;
  ls.p = ref + ls.wi * (2 * radius_);
  ls.pdf = 1 / solid_angle_;
  return ls;
}

Color SunLight::Background(const Vec3& d) const { return InDisc(d) ? L_ : Color(0.f); }

float SunLight::PdfBackground(const Vec3& d) const { return InDisc(d) ? 1 / solid_angle_ : 0; }

EmissionSample SunLight::SampleLe(Vec2 u_pos, Vec2 u_dir) const {
  return InfiniteEmission(SampleDirection(u_pos), L_, 1 / solid_angle_, center_, radius_, u_dir);
}

// A path travelling along d comes from the light's direction -d.
EmissionPdf SunLight::PdfLe(const Vec3&, const Vec3& d) const {
  return {1 / (kPi * radius_ * radius_), PdfBackground(-d)};
}

}  // namespace bdlc
