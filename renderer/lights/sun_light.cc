#include "renderer/lights/sun_light.h"

#include <cmath>

#include "renderer/core/math.h"

namespace bdlc {

SunLight::SunLight(const Vec3& toward_sun, float half_angle, Color radiance)
    : frame_(Frame::FromNormal(Normalize(toward_sun))), L_(radiance) {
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
  return SampleToward(ref, SampleDirection(u), L_, 1 / solid_angle_);
}

Color SunLight::Background(const Vec3& d) const { return InDisc(d) ? L_ : Color(0.f); }

float SunLight::PdfBackground(const Vec3& d) const { return InDisc(d) ? 1 / solid_angle_ : 0; }

EmissionSample SunLight::SampleLe(Vec2 u_pos, Vec2 u_dir) const {
  return EmissionToward(SampleDirection(u_pos), L_, 1 / solid_angle_, u_dir);
}

}  // namespace bdlc
