// `bdlc compare IMAGE REFERENCE [--json]`: error metrics of an image.
#pragma once

#include <string>

namespace bdlc {

int RunCompare(const std::string& image, const std::string& reference, bool json);

}  // namespace bdlc
