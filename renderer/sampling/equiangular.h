// Equiangular sampling of a distance along a ray toward a point (Kulla &
// Fajardo 2012, "Importance sampling techniques for path tracing in
// participating media"): t on [0, length] with density ∝ 1/(h² + (t − Δ)²),
// Δ the distance along the ray to the point's foot and h the point's
// distance from the ray — uniform in the angle seen from the point, which
// cancels the 1/d² of single scattering from a point light.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "renderer/core/vec.h"

namespace bdlc {

class Equiangular {
 public:
  // The sampler for the segment from `o` along unit `d` over [0, length]
  // (length may be infinite) toward `light`; none where the ray passes
  // through the light (h ≈ 0: the density has no finite normalisation).
  static std::optional<Equiangular> Toward(const Vec3& o, const Vec3& d, float length,
                                           const Vec3& light) {
    return Toward(o, d, 0, length, light);
  }
  // The same over [t_a, t_b] (t_b may be infinite).
  static std::optional<Equiangular> Toward(const Vec3& o, const Vec3& d, float t_a, float t_b,
                                           const Vec3& light) {
    float length = t_b;
    Vec3 v = light - o;
    double delta = Dot(v, d);
    Vec3 foot = v - d * float(delta);
    double h = std::sqrt(double(Dot(foot, foot)));
    if (!(h > 1e-6 * std::sqrt(double(Dot(v, v)))) || !(length > t_a) || !(t_a >= 0)) return std::nullopt;
    Equiangular e;
    e.delta_ = delta;
    e.h_ = h;
    e.t_a_ = t_a;
    e.length_ = length;
    e.theta_a_ = std::atan2(double(t_a) - delta, h);
    e.theta_b_ = std::isinf(length) ? kPiD / 2 : std::atan2(double(length) - delta, h);
    if (!(e.theta_b_ > e.theta_a_)) return std::nullopt;
    return e;
  }

  // t in [t_a, t_b] from u in [0, 1).
  float Sample(float u) const {
    double theta = theta_a_ + double(u) * (theta_b_ - theta_a_);
    double t = delta_ + h_ * std::tan(theta);
    return float(t < t_a_ ? t_a_ : t < length_ ? t : length_);
  }
  // The density of t (0 outside the segment's angles).
  double Pdf(float t) const {
    double x = double(t) - delta_;
    return h_ / ((theta_b_ - theta_a_) * (h_ * h_ + x * x));
  }

 private:
  static constexpr double kPiD = 3.14159265358979323846;
  double delta_ = 0, h_ = 0, theta_a_ = 0, theta_b_ = 0, t_a_ = 0, length_ = 0;
};

// The part [t_a, t_b] of the ray o + t d (unit d), t in [0, t_max], inside
// the cone of unit `axis` and half angle acos(cos_half) < 90° at `apex`:
// a line meets a convex cone in one interval. None if it misses it.
inline std::optional<std::pair<float, float>> RayInCone(const Vec3& o, const Vec3& d, float t_max,
                                                         const Vec3& apex, const Vec3& axis,
                                                         float cos_half) {
  Vec3 w = o - apex;
  auto inside = [&](double t) {
    Vec3 v = w + d * float(t);
    return double(Dot(v, axis)) >= double(cos_half) * std::sqrt(double(Dot(v, v)));
  };
  // Where the inequality can change: the roots of (v·a)² − k²|v|² and of v·a.
  double da = Dot(d, axis), wa = Dot(w, axis), k2 = double(cos_half) * cos_half;
  double A = da * da - k2, B = 2 * (da * wa - k2 * Dot(d, w)), C = wa * wa - k2 * Dot(w, w);
  double cuts[5] = {0, 0, 0, 0, 0};
  int n = 0;
  cuts[n++] = 0;
  auto add = [&](double t) {
    if (t > 0 && t < t_max) cuts[n++] = t;
  };
  if (std::abs(A) > 1e-12) {
    double disc = B * B - 4 * A * C;
    if (disc >= 0) {
      double r = std::sqrt(disc), q = -0.5 * (B + (B >= 0 ? r : -r));
      add(q / A);
      if (q != 0) add(C / q);
    }
  } else if (B != 0) {
    add(-C / B);
  }
  if (da != 0) add(-wa / da);
  for (int i = 1; i < n; ++i)  // at most four: an insertion sort
    for (int j = i; j > 0 && cuts[j] < cuts[j - 1]; --j) std::swap(cuts[j], cuts[j - 1]);
  double lo = -1, hi = -1;
  for (int i = 0; i < n; ++i) {
    double a = cuts[i], b = i + 1 < n ? cuts[i + 1] : double(t_max);
    double mid = std::isinf(b) ? a + 1 + a : 0.5 * (a + b);
    if (!inside(mid)) continue;
    if (lo < 0) lo = a;
    hi = b;
  }
  if (lo < 0) return std::nullopt;
  return std::pair{float(lo), float(hi)};
}

}  // namespace bdlc
