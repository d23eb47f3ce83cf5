#include "renderer/image/metrics.h"

#include <algorithm>
#include <cmath>

#include "renderer/core/error.h"

namespace bdlc {

size_t CountNonFinite(const Image& image) {
  return size_t(std::count_if(image.pixels.begin(), image.pixels.end(),
                              [](const Color& c) { return !c.IsFinite(); }));
}

double MeanLuminance(const Image& image) {
  double sum = 0;
  size_t n = 0;
  for (const Color& c : image.pixels) {
    if (!c.IsFinite()) continue;
    sum += c.Luminance();
    ++n;
  }
  return n ? sum / n : 0;
}

ImageMetrics CompareImages(const Image& image, const Image& reference) {
  if (image.width != reference.width || image.height != reference.height) {
    ThrowInputError("", "images differ in size: {}x{} vs reference {}x{}", image.width,
                    image.height, reference.width, reference.height);
  }
  constexpr double kEpsilon = 0.01;
  ImageMetrics m;
  double sum_rel = 0, sum_sq = 0, lum = 0, ref_lum = 0;
  size_t n = 0;
  std::vector<double> per_pixel;  // relMSE of each finite pixel, for the trimmed mean
  per_pixel.reserve(image.pixels.size());
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const Color& x = image.pixels[i];
    const Color& r = reference.pixels[i];
    bool fx = x.IsFinite(), fr = r.IsFinite();
    m.nonfinite_pixels += !fx;
    m.reference_nonfinite_pixels += !fr;
    if (!fx || !fr) continue;
    double pixel_rel = 0;
    for (int c = 0; c < 3; ++c) {
      double d = double(x[c]) - r[c];
      pixel_rel += d * d / (double(r[c]) * r[c] + kEpsilon);
      sum_sq += d * d;
      m.max_abs_error = std::max(m.max_abs_error, std::abs(d));
    }
    sum_rel += pixel_rel;
    per_pixel.push_back(pixel_rel);
    lum += x.Luminance();
    ref_lum += r.Luminance();
    ++n;
  }
  if (n) {
    m.rel_mse = sum_rel / (3.0 * n);
    size_t kept = n - n / 1000;
    std::nth_element(per_pixel.begin(), per_pixel.begin() + ptrdiff_t(kept - 1), per_pixel.end());
    double sum_kept = 0;
    for (size_t i = 0; i < kept; ++i) sum_kept += per_pixel[i];
    m.rel_mse_trimmed = sum_kept / (3.0 * double(kept));
    m.rmse = std::sqrt(sum_sq / (3.0 * n));
    m.mean_luminance = lum / n;
    m.reference_mean_luminance = ref_lum / n;
    m.energy_ratio = ref_lum > 0 ? lum / ref_lum : (lum == 0 ? 1 : INFINITY);
  }
  return m;
}

BiasNoise SplitBiasNoise(const std::vector<Image>& runs, const Image& reference) {
  if (runs.size() < 2) ThrowInputError("", "a bias and noise split needs at least two runs, got {}", runs.size());
  for (const Image& run : runs)
    if (run.width != reference.width || run.height != reference.height)
      ThrowInputError("", "images differ in size: {}x{} vs reference {}x{}", run.width, run.height,
                      reference.width, reference.height);
  constexpr double kEpsilon = 0.01;  // as CompareImages
  double k = double(runs.size());
  double sum_run = 0, sum_mean = 0, sum_var = 0;
  size_t n = 0;
  for (size_t i = 0; i < reference.pixels.size(); ++i) {
    bool finite = reference.pixels[i].IsFinite();
    for (const Image& run : runs) finite = finite && run.pixels[i].IsFinite();
    if (!finite) continue;
    ++n;
    for (int c = 0; c < 3; ++c) {
      double r = reference.pixels[i][c], w = 1 / (r * r + kEpsilon);
      double mean = 0;
      for (const Image& run : runs) mean += run.pixels[i][c];
      mean /= k;
      double var = 0;
      for (const Image& run : runs) {
        double x = run.pixels[i][c];
        var += (x - mean) * (x - mean);
        sum_run += (x - r) * (x - r) * w;
      }
      sum_var += var / (k - 1) * w;
      sum_mean += (mean - r) * (mean - r) * w;
    }
  }
  BiasNoise b;
  b.runs = int(runs.size());
  if (!n) return b;
  double cells = 3.0 * double(n);
  b.mean_rel_mse = sum_run / (cells * k);
  b.rel_mse_of_mean = sum_mean / cells;
  b.noise = sum_var / cells;
  b.bias2 = std::max(0.0, b.rel_mse_of_mean - b.noise / k);
  return b;
}

}  // namespace bdlc
