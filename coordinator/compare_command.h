// `bdlc compare IMAGE... REFERENCE [--json]`: error metrics of an image
// against a reference; given several renders that differ only in their
// seed, their mean image's metrics and the error split into bias and noise.
#pragma once

#include <string>
#include <vector>

namespace bdlc {

// `mean_out`, if not empty: where to write the images' mean (an EXR).
int RunCompare(const std::vector<std::string>& images, const std::string& reference, bool json,
               const std::string& mean_out = "");

}  // namespace bdlc
