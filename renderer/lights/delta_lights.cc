#include "renderer/lights/delta_lights.h"

#include <cmath>

#include "renderer/core/math.h"

namespace bdlc {

LightSample PointLight::SampleLi(const Vec3& ref, Vec2) const {
  Vec3 d = p_ - ref;
  float dist2 = LengthSquared(d);
  if (!(dist2 > 0)) return {};
  float dist = std::sqrt(dist2);
  LightSample ls;
  ls.wi = d / dist;
  ls.p = p_;
  ls.distance = dist;
  ls.radiance = I_ / dist2;
  ls.pdf = 1;
  ls.delta = true;
  return ls;
}

SpotLight::SpotLight(Vec3 position, Frame frame, Color intensity, float cutoff_deg,
                     float beam_deg)
    : Light(Kind::kDelta),
      p_(position),
      frame_(frame),
      I_(intensity),
      cutoff_(cutoff_deg * kPi / 180),
      beam_(std::min(beam_deg, cutoff_deg) * kPi / 180),
      cos_cutoff_(std::cos(cutoff_)),
      cos_beam_(std::cos(beam_)) {}

float SpotLight::Falloff(const Vec3& local) const {
  float c = local.z;
  if (c <= cos_cutoff_) return 0;
  if (c >= cos_beam_) return 1;
  return (cutoff_ - SafeAcos(c)) / (cutoff_ - beam_);
}

LightSample SpotLight::SampleLi(const Vec3& ref, Vec2) const {
  Vec3 d = p_ - ref;
  float dist2 = LengthSquared(d);
  if (!(dist2 > 0)) return {};
  float dist = std::sqrt(dist2);
  LightSample ls;
  ls.wi = d / dist;
  float falloff = Falloff(frame_.ToLocal(-ls.wi));
  if (falloff == 0) return {};
  ls.p = p_;
  ls.distance = dist;
  ls.radiance = I_ * (falloff / dist2);
  ls.pdf = 1;
  ls.delta = true;
  return ls;
}

Color SpotLight::Power() const {
  // Solid angle of the full beam plus half of the transition ring.
  return I_ * (2 * kPi * (1 - 0.5f * (cos_cutoff_ + cos_beam_)));
}

LightSample DirectionalLight::SampleLi(const Vec3& ref, Vec2) const {
  LightSample ls;
  ls.wi = -d_;
  ls.radiance = E_;
  // A point beyond the scene's bounding sphere in the light's direction.
  ls.distance = 2 * radius_;
  ls.p = ref + ls.wi * ls.distance;
  ls.pdf = 1;
  ls.delta = true;
  return ls;
}

}  // namespace bdlc
