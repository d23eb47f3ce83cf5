// `bdlc compare IMAGE... REFERENCE [--json] [--mean OUT] [--mask MASK]`:
// error metrics of an image against a reference; given several renders
// that differ only in their seed, their mean image's metrics and the error
// split into bias and noise. With a mask, over its pixels of luminance
// ≥ 0.5 only (a region: where an object is seen).
#pragma once

#include <string>
#include <vector>

namespace bdlc {

// `mean_out`, if not empty: where to write the images' mean (an EXR);
// `mask`, if not empty: the image whose bright pixels the metrics cover.
int RunCompare(const std::vector<std::string>& images, const std::string& reference, bool json,
               const std::string& mean_out = "", const std::string& mask = "");

}  // namespace bdlc
