// False colour for scalar images (relative error, cut size): a perceptually
// uniform colour map (viridis: dark blue for low, yellow for high), on a
// linear or log scale.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace bdlc {

using Rgb8 = std::array<uint8_t, 3>;

// t in [0, 1], clamped; a non-finite t is the low end.
Rgb8 Viridis(double t);

// Each value mapped to its colour over [lo, hi]; on a log scale values at
// or below zero take the low end. Returns RGB bytes, three per value.
std::vector<uint8_t> FalseColor(const std::vector<double>& values, double lo, double hi, bool log);

}  // namespace bdlc
