// The adaptation luminance L_a of Walter et al. 2012 (eq. 6, C_clamp =
// L_a / (800 I_avg)): "the brightness of a mid-grey surface in the image".
//
// Estimated as the log-average of the image's luminances weighted by
// luminance, exp(Σ L ln L / Σ L), after a 3×3 median filter:
// - weighted by luminance, the average is over where the image's light is:
//   unlit pixels weigh nothing, so a dark room lit by one spot adapts to the
//   lit patch. The clamp removes light in proportion to how far a pixel is
//   above L_a, so adapting to the dark majority (a plain log-average: 1e-5
//   in such a room) clamps away nearly all the light there is;
// - the median removes isolated hot pixels, which would otherwise carry
//   much of the weight;
// - emitters are not surfaces: the caller passes light reflected by
//   surfaces only (see EstimateAdaptationLuminance), so a directly visible
//   light does not raise L_a.
// For an ordinary image, with log-normal luminances of spread σ, this is
// e^{σ²} times the plain log-average: about 2× on the Cornell box.
#pragma once

#include <vector>

namespace bdlc {

// `luminance`: width × height values, row by row. Values that are not
// positive and finite count as unlit. Returns 0 when no pixel is lit.
float AdaptationLuminance(const std::vector<float>& luminance, int width, int height);

}  // namespace bdlc
