#include "renderer/lights/hosek_wilkie_sky.h"

#include <algorithm>
#include <cmath>

#include "renderer/lights/hosek_wilkie_data.h"

namespace bdlc {

namespace {

constexpr int kTurbidities = 10, kControlPoints = 6, kParams = 9;

// Weights of the quintic Bézier's six control points at x in [0, 1].
void BezierWeights(double x, double w[kControlPoints]) {
  double y = 1 - x;
  w[0] = y * y * y * y * y;
  w[1] = 5 * y * y * y * y * x;
  w[2] = 10 * y * y * y * x * x;
  w[3] = 10 * y * y * x * x * x;
  w[4] = 5 * y * x * x * x * x;
  w[5] = x * x * x * x * x;
}

// The (albedo, turbidity) fits to blend, and how much of each: the tables
// hold ground albedo 0 and 1 and integer turbidities 1..10, blended linearly.
struct Blend {
  int albedo[4], turbidity[4];  // turbidity as a table index, 0..9
  double weight[4];
  int count = 0;
};

Blend BlendFor(double turbidity, double albedo) {
  int low = std::clamp(int(std::floor(turbidity)), 1, kTurbidities);
  double rem = std::clamp(turbidity - low, 0.0, 1.0);
  Blend b;
  auto add = [&](int a, int t, double w) {
    if (w == 0) return;
    b.albedo[b.count] = a;
    b.turbidity[b.count] = t - 1;
    b.weight[b.count] = w;
    ++b.count;
  };
  add(0, low, (1 - albedo) * (1 - rem));
  add(1, low, albedo * (1 - rem));
  if (low < kTurbidities) {
    add(0, low + 1, (1 - albedo) * rem);
    add(1, low + 1, albedo * rem);
  }
  return b;
}

}  // namespace

HosekWilkieSky::HosekWilkieSky(double turbidity, Color albedo, double solar_elevation) {
  // The fits run over the cube root of the normalised elevation, which
  // spends their control points near the horizon where the sky changes most.
  constexpr double kHalfPi = 1.57079632679489661923;
  double x = std::cbrt(std::clamp(solar_elevation / kHalfPi, 0.0, 1.0));
  double w[kControlPoints];
  BezierWeights(x, w);
  const float channel_albedo[3] = {albedo.r, albedo.g, albedo.b};
  for (int c = 0; c < 3; ++c) {
    Blend blend = BlendFor(turbidity, channel_albedo[c]);
    for (int i = 0; i < kParams; ++i) params_[c][i] = 0;
    scale_[c] = 0;
    for (int k = 0; k < blend.count; ++k) {
      int fit = (c * 2 + blend.albedo[k]) * kTurbidities + blend.turbidity[k];
      const double* coefficients = kHosekWilkieRgbCoefficients + fit * kControlPoints * kParams;
      const double* radiance = kHosekWilkieRgbRadiance + fit * kControlPoints;
      for (int p = 0; p < kControlPoints; ++p) {
        double weight = blend.weight[k] * w[p];
        for (int i = 0; i < kParams; ++i) params_[c][i] += weight * coefficients[p * kParams + i];
        scale_[c] += weight * radiance[p];
      }
    }
  }
}

Color HosekWilkieSky::Radiance(double theta, double gamma) const {
  double cos_theta = std::max(std::cos(theta), 0.0);
  double cos_gamma = std::cos(gamma);
  double out[3];
  for (int c = 0; c < 3; ++c) {
    const double* p = params_[c];
    double h = p[8];
    double mie = (1 + cos_gamma * cos_gamma) / std::pow(1 + h * h - 2 * h * cos_gamma, 1.5);
    double f = (1 + p[0] * std::exp(p[1] / (cos_theta + 0.01))) *
               (p[2] + p[3] * std::exp(p[4] * gamma) + p[5] * cos_gamma * cos_gamma + p[6] * mie +
                p[7] * std::sqrt(cos_theta));
    out[c] = f * scale_[c];
  }
  return Color(float(out[0]), float(out[1]), float(out[2]));
}

}  // namespace bdlc
