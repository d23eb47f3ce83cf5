#include "renderer/image/adaptation.h"

#include <algorithm>
#include <cmath>

namespace bdlc {
namespace {

float Lit(float v) { return v > 0 && std::isfinite(v) ? v : 0; }

}  // namespace

float AdaptationLuminance(const std::vector<float>& luminance, int width, int height) {
  double weight = 0, weighted_log = 0;
  float window[9];
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      // The median of the 3×3 neighbourhood (clipped at the border; the
      // upper median of an even count).
      int n = 0;
      for (int yy = std::max(0, y - 1); yy <= std::min(height - 1, y + 1); ++yy)
        for (int xx = std::max(0, x - 1); xx <= std::min(width - 1, x + 1); ++xx)
          window[n++] = Lit(luminance[size_t(yy) * width + xx]);
      std::nth_element(window, window + n / 2, window + n);
      double v = window[n / 2];
      if (v > 0) {
        weight += v;
        weighted_log += v * std::log(v);
      }
    }
  }
  return weight > 0 ? float(std::exp(weighted_log / weight)) : 0.f;
}

}  // namespace bdlc
