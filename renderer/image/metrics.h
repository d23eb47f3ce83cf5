// Error of an image against a reference.
#pragma once

#include <cstddef>
#include <vector>

#include "renderer/image/image.h"

namespace bdlc {

struct ImageMetrics {
  double rel_mse = 0;  // mean over pixels and channels of (x-r)²/(r²+ε), ε = 0.01
  // The same without the pixels of the largest error, a 1/1000th of them
  // (rounded down), as Müller et al. 2017 report it: a few fireflies in a
  // path-traced reference or image otherwise decide relMSE alone.
  double rel_mse_trimmed = 0;
  double rmse = 0;     // sqrt(mean (x-r)²)
  double mean_luminance = 0, reference_mean_luminance = 0;
  double energy_ratio = 0;  // mean_luminance / reference_mean_luminance
  double max_abs_error = 0;
  size_t nonfinite_pixels = 0;            // in the image
  size_t reference_nonfinite_pixels = 0;  // in the reference
};

// Non-finite pixels in either image are counted and left out of the errors.
// Throws InputError when the sizes differ.
ImageMetrics CompareImages(const Image& image, const Image& reference);

// K ≥ 2 renders of one estimator that differ only in their seed, against a
// reference, in relMSE units (each pixel and channel's squares over r² + ε
// as CompareImages weighs them). One render's expected relMSE is bias² +
// noise; the mean image's is bias² + noise / K, from which bias² is read.
// A reference's own noise counts as bias here: it must be well below it.
struct BiasNoise {
  int runs = 0;
  double mean_rel_mse = 0;     // of each run, averaged
  double rel_mse_of_mean = 0;  // of the runs' mean image
  double noise = 0;            // the per-pixel variance across runs (K − 1 denominator)
  double bias2 = 0;            // rel_mse_of_mean − noise / K, at least 0
};
// Pixels non-finite in any image are left out. Throws InputError when
// fewer than two runs are given or the sizes differ.
BiasNoise SplitBiasNoise(const std::vector<Image>& runs, const Image& reference);
size_t CountNonFinite(const Image& image);
double MeanLuminance(const Image& image);

}  // namespace bdlc
