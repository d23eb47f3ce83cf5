// Error of an image against a reference.
#pragma once

#include <cstddef>

#include "renderer/image/image.h"

namespace bdlc {

struct ImageMetrics {
  double rel_mse = 0;  // mean over pixels and channels of (x-r)²/(r²+ε), ε = 0.01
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
size_t CountNonFinite(const Image& image);
double MeanLuminance(const Image& image);

}  // namespace bdlc
