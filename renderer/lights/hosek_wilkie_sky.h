// The Hosek–Wilkie analytic sky model (Hosek and Wilkie, "An Analytic Model
// for Full Spectral Sky-Dome Radiance", SIGGRAPH 2012), RGB version.
//
// For a turbidity, a ground albedo and the sun's elevation, the model blends
// its tabulated fits (hosek_wilkie_data.h) into nine parameters A..I per
// channel; the radiance toward a direction θ from the zenith and γ from the
// sun is then
//   F(θ, γ) = (1 + A e^{B / (cos θ + 0.01)})
//             · (C + D e^{E γ} + F cos²γ + G χ(H, γ) + I √cos θ),
//   χ(H, γ) = (1 + cos²γ) / (1 + H² − 2 H cos γ)^{3/2},
// times the channel's radiance scale.
#pragma once

#include "renderer/core/vec.h"

namespace bdlc {

class HosekWilkieSky {
 public:
  // turbidity in [1, 10]; ground albedo per channel in [0, 1]; the sun's
  // elevation above the horizon in [0, π/2] radians.
  HosekWilkieSky(double turbidity, Color albedo, double solar_elevation);

  // The model's RGB radiance toward a direction θ from the zenith (θ < π/2)
  // and γ from the sun (radians), as the authors' sample implementation
  // returns it (a linear-RGB fit of the spectral model; not clamped).
  Color Radiance(double theta, double gamma) const;

 private:
  double params_[3][9];
  double scale_[3];
};

}  // namespace bdlc
