// The Hosek–Wilkie sky model's RGB tables: data by Lukas Hosek and Alexander
// Wilkie (3-clause BSD; the notice is in hosek_wilkie_data.cc).
#pragma once

namespace bdlc {

// Quintic Bézier control points over the solar elevation of the model's
// nine parameters A..I: [channel r, g, b][ground albedo 0, 1][turbidity − 1]
// [control point][parameter].
// Flat, in that order.
extern const double kHosekWilkieRgbCoefficients[3 * 2 * 10 * 6 * 9];
// The same for the radiance scale of each channel.
extern const double kHosekWilkieRgbRadiance[3 * 2 * 10 * 6];

}  // namespace bdlc
