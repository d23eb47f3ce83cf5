#include "renderer/scene/spectrum.h"

#include <cmath>

namespace bdlc {
namespace {

// Piecewise Gaussian lobe of Wyman et al. 2013, eq. 1.
double Lobe(double lambda, double mu, double sigma_lo, double sigma_hi) {
  double t = (lambda - mu) / (lambda < mu ? sigma_lo : sigma_hi);
  return std::exp(-0.5 * t * t);
}
double XBar(double l) {
  return 1.056 * Lobe(l, 599.8, 37.9, 31.0) + 0.362 * Lobe(l, 442.0, 16.0, 26.7) -
         0.065 * Lobe(l, 501.1, 20.4, 26.2);
}
double YBar(double l) { return 0.821 * Lobe(l, 568.8, 46.9, 40.5) + 0.286 * Lobe(l, 530.9, 16.3, 31.1); }
double ZBar(double l) { return 1.217 * Lobe(l, 437.0, 11.8, 36.0) + 0.681 * Lobe(l, 459.0, 26.0, 13.8); }

double Interpolate(std::span<const SpectrumSample> s, double lambda) {
  if (s.size() == 1) return s[0].value;
  if (lambda < s.front().wavelength_nm || lambda > s.back().wavelength_nm) return 0;
  for (size_t i = 1; i < s.size(); ++i) {
    if (lambda <= s[i].wavelength_nm) {
      double a = s[i - 1].wavelength_nm, b = s[i].wavelength_nm;
      double t = b > a ? (lambda - a) / (b - a) : 0;
      return s[i - 1].value + t * (s[i].value - s[i - 1].value);
    }
  }
  return s.back().value;
}

}  // namespace

Vec3 SpectrumToXyz(std::span<const SpectrumSample> samples) {
  // 1 nm steps over the observer's support, as Mitsuba 0.6 does.
  double x = 0, y = 0, z = 0, y_sum = 0;
  for (int lambda = 360; lambda <= 830; ++lambda) {
    double v = Interpolate(samples, lambda);
    double yb = YBar(lambda);
    x += XBar(lambda) * v;
    y += yb * v;
    z += ZBar(lambda) * v;
    y_sum += yb;
  }
  return Vec3(float(x / y_sum), float(y / y_sum), float(z / y_sum));
}

Color XyzToLinearRgb(const Vec3& c) {
  return Color(3.240479f * c.x - 1.537150f * c.y - 0.498535f * c.z,
               -0.969256f * c.x + 1.875991f * c.y + 0.041556f * c.z,
               0.055648f * c.x - 0.204043f * c.y + 1.057311f * c.z);
}

Color SpectrumToRgb(std::span<const SpectrumSample> samples) {
  Color rgb = XyzToLinearRgb(SpectrumToXyz(samples));
  // Out-of-gamut spectra give small negative components; physical inputs
  // (reflectance, radiance) are non-negative, so clamp as Mitsuba does.
  return Color(std::max(rgb.r, 0.f), std::max(rgb.g, 0.f), std::max(rgb.b, 0.f));
}

}  // namespace bdlc
