// Equiangular sampling of a distance along a ray toward a point (Kulla &
// Fajardo 2012, "Importance sampling techniques for path tracing in
// participating media"): t on [0, length] with density ∝ 1/(h² + (t − Δ)²),
// Δ the distance along the ray to the point's foot and h the point's
// distance from the ray — uniform in the angle seen from the point, which
// cancels the 1/d² of single scattering from a point light.
#pragma once

#include <cmath>
#include <optional>

#include "renderer/core/vec.h"

namespace bdlc {

class Equiangular {
 public:
  // The sampler for the segment from `o` along unit `d` over [0, length]
  // (length may be infinite) toward `light`; none where the ray passes
  // through the light (h ≈ 0: the density has no finite normalisation).
  static std::optional<Equiangular> Toward(const Vec3& o, const Vec3& d, float length,
                                           const Vec3& light) {
    Vec3 v = light - o;
    double delta = Dot(v, d);
    Vec3 foot = v - d * float(delta);
    double h = std::sqrt(double(Dot(foot, foot)));
    if (!(h > 1e-6 * std::sqrt(double(Dot(v, v)))) || !(length > 0)) return std::nullopt;
    Equiangular e;
    e.delta_ = delta;
    e.h_ = h;
    e.length_ = length;
    e.theta_a_ = std::atan2(-delta, h);
    e.theta_b_ = std::isinf(length) ? kPiD / 2 : std::atan2(double(length) - delta, h);
    if (!(e.theta_b_ > e.theta_a_)) return std::nullopt;
    return e;
  }

  // t in [0, length] from u in [0, 1).
  float Sample(float u) const {
    double theta = theta_a_ + double(u) * (theta_b_ - theta_a_);
    double t = delta_ + h_ * std::tan(theta);
    return float(t < 0 ? 0 : t < length_ ? t : length_);
  }
  // The density of t (0 outside the segment's angles).
  double Pdf(float t) const {
    double x = double(t) - delta_;
    return h_ / ((theta_b_ - theta_a_) * (h_ * h_ + x * x));
  }

 private:
  static constexpr double kPiD = 3.14159265358979323846;
  double delta_ = 0, h_ = 0, theta_a_ = 0, theta_b_ = 0, length_ = 0;
};

}  // namespace bdlc
