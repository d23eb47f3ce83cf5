#include "renderer/media/homogeneous_medium.h"

#include <cmath>

namespace bdlc {
namespace {

float Attenuation(float sigma, float length) {
  return sigma > 0 ? std::exp(-sigma * length) : 1.f;  // 0·∞ would be NaN
}

}  // namespace

HomogeneousMedium::HomogeneousMedium(Color sigma_t, Color albedo,
                                     std::unique_ptr<PhaseFunction> phase)
    : Medium(std::move(phase)), sigma_t_(sigma_t), sigma_s_(albedo * sigma_t) {}

Color HomogeneousMedium::Transmittance(float length) const {
  return {Attenuation(sigma_t_.r, length), Attenuation(sigma_t_.g, length),
          Attenuation(sigma_t_.b, length)};
}

MediumSample HomogeneousMedium::SampleDistance(const Vec3&, const Vec3&, float length,
                                               Sampler& sampler) const {
  float u_channel = sampler.Next1D(), u = sampler.Next1D();
  MediumSample s;
  bool gray = sigma_t_.r == sigma_t_.g && sigma_t_.g == sigma_t_.b;
  float sigma = sigma_t_[std::min(2, int(u_channel * 3))];
  float t = sigma > 0 ? -std::log1p(-u) / sigma : kInfinity;
  if (t < length) {
    Color tr = Transmittance(t);
    s.scattered = true;
    s.t = t;
    s.sigma_s = sigma_s_;
    if (gray) {
      // Analog tracking: density σ e^{−σt} cancels all but the albedo.
      s.pdf = sigma * tr.r;
      s.weight = sigma_s_ / sigma;
    } else {
      s.pdf = (sigma_t_ * tr).Average();
      s.weight = sigma_s_ * tr / s.pdf;
    }
    return s;
  }
  s.t = length;
  Color tr = Transmittance(length);
  s.pdf = gray ? tr.r : tr.Average();
  s.weight = gray ? Color(1) : (s.pdf > 0 ? tr / s.pdf : Color());
  return s;
}

float HomogeneousMedium::FlightDensity(float t) const {
  // As SampleDistance computes its pdf: the mean over the channels.
  bool gray = sigma_t_.r == sigma_t_.g && sigma_t_.g == sigma_t_.b;
  Color tr = Transmittance(t);
  return gray ? sigma_t_.r * tr.r : (sigma_t_ * tr).Average();
}

Color HomogeneousMedium::Transmittance(const Vec3&, const Vec3&, float length, Sampler&) const {
  return Transmittance(length);
}

Color HomogeneousMedium::WeightTransmittance(const Vec3&, const Vec3&, float length) const {
  return Transmittance(length);
}

}  // namespace bdlc
