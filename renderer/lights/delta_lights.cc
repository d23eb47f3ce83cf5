#include "renderer/lights/delta_lights.h"

#include <cmath>

#include "renderer/core/math.h"
#include "renderer/sampling/warp.h"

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
      cos_beam_(std::cos(beam_)) {
  // ∫ falloff dω = 2π ∫ falloff(θ) sin θ dθ: 2π(1 − cos θc) with no transition
  // ring, else 2π(1 − (sin θc − sin θb) / (θc − θb)) (the linear ramp in θ
  // integrated by parts).
  falloff_integral_ = cutoff_ - beam_ > 1e-6f
                          ? 2 * kPi * (1 - (std::sin(cutoff_) - std::sin(beam_)) / (cutoff_ - beam_))
                          : 2 * kPi * (1 - cos_cutoff_);
}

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

EmissionSample PointLight::SampleLe(Vec2, Vec2 u_dir) const {
  EmissionSample e;
  e.p = p_;
  e.d = SquareToUniformSphere(u_dir);
  e.weight = I_ * (4 * kPi);  // I / (1/4π)
  e.vpl_intensity = e.weight;
  e.vpl_alpha_d = 4 * kPi;
  e.pattern = EmitterPattern::kIsotropic;
  e.valid = true;
  return e;
}

EmissionSample SpotLight::SampleLe(Vec2, Vec2 u_dir) const {
  EmissionSample e;
  Vec3 local = SquareToUniformCone(u_dir, cos_cutoff_);
  float falloff = Falloff(local);
  if (falloff == 0) return e;
  e.p = p_;
  e.n = frame_.n;
  e.d = frame_.ToWorld(local);
  e.weight = I_ * (falloff / UniformConePdf(cos_cutoff_));
  // The flux of the whole beam, with D = falloff / ∫ falloff: the path's own
  // weight varies with the falloff, which D already carries.
  e.vpl_intensity = I_ * falloff_integral_;
  e.vpl_alpha_d = falloff_integral_;
  e.pattern = EmitterPattern::kSpot;
  e.valid = true;
  return e;
}

EmissionPdf PointLight::PdfLe(const Vec3&, const Vec3&) const { return {1, UniformSpherePdf()}; }

EmissionPdf SpotLight::PdfLe(const Vec3&, const Vec3& d) const {
  return {1, Falloff(frame_.ToLocal(d)) > 0 ? UniformConePdf(cos_cutoff_) : 0.f};
}

EmissionPdf DirectionalLight::PdfLe(const Vec3&, const Vec3&) const {
  return {1 / (kPi * radius_ * radius_), 1};
}

Color SpotLight::Power() const { return I_ * falloff_integral_; }

// Parallel light enters through a disk of the scene's bounding radius,
// perpendicular to it, one radius before the scene's centre.
EmissionSample DirectionalLight::SampleLe(Vec2 u_pos, Vec2) const {
  EmissionSample e;
  Frame f = Frame::FromNormal(d_);
  Vec2 disk = SquareToDisk(u_pos) * radius_;
  e.p = center_ - d_ * radius_ + f.s * disk.x + f.t * disk.y;
  e.n = -d_;
  e.d = d_;
  e.weight = E_ * (kPi * radius_ * radius_);
  e.vpl_intensity = e.weight;
  e.vpl_alpha_d = kPi * radius_ * radius_;
  e.pattern = EmitterPattern::kInfinite;
  e.valid = true;
  return e;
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
