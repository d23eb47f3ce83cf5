#include "renderer/image/false_color.h"

#include <algorithm>
#include <cmath>

namespace bdlc {

Rgb8 Viridis(double t) {
  // viridis (matplotlib's default map, CC0) at nine evenly spaced stops;
  // linear between them is within a few levels of the full table.
  static constexpr double kStops[9][3] = {
      {68, 1, 84},    {71, 44, 122},  {59, 81, 139},   {44, 113, 142}, {33, 144, 141},
      {39, 173, 129}, {92, 200, 99},  {170, 220, 50},  {253, 231, 37}};
  if (!std::isfinite(t)) t = 0;
  t = std::clamp(t, 0.0, 1.0) * 8;
  int i = std::min(int(t), 7);
  double f = t - i;
  Rgb8 c;
  for (int k = 0; k < 3; ++k) c[size_t(k)] = uint8_t(std::lround(kStops[i][k] + f * (kStops[i + 1][k] - kStops[i][k])));
  return c;
}

std::vector<uint8_t> FalseColor(const std::vector<double>& values, double lo, double hi, bool log) {
  std::vector<uint8_t> rgb;
  rgb.reserve(values.size() * 3);
  double a = log ? std::log(lo) : lo, b = log ? std::log(hi) : hi;
  for (double v : values) {
    double x = log ? (v > 0 ? std::log(v) : a) : v;
    Rgb8 c = Viridis(b > a ? (x - a) / (b - a) : 0);
    rgb.insert(rgb.end(), c.begin(), c.end());
  }
  return rgb;
}

}  // namespace bdlc
