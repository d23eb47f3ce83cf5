#include "renderer/subsurface/dipole_fit.h"

#include <cmath>

#include <fmt/format.h>

#include "renderer/materials/fresnel.h"

namespace bdlc {

std::optional<DipoleFit> FitBurleyToDipole(const Color& sigma_s_reduced, const Color& sigma_a, float eta,
                                           std::string* why) {
  double f_dr = eta == 1 ? 0.0 : FresnelDiffuseReflectance(1 / eta);
  double k = (1 + f_dr) / (1 - f_dr);
  DipoleFit fit;
  for (int c = 0; c < 3; ++c) {
    double ss = sigma_s_reduced[c], sa = sigma_a[c], st = ss + sa;
    if (!(st > 0) || !std::isfinite(st)) {
      *why = fmt::format("channel {} has no extinction (sigma_t' = {})", c, st);
      return std::nullopt;
    }
    if (!(sa > 0)) {
      *why = fmt::format("channel {} has no absorption: light under the surface never dies, no finite radius", c);
      return std::nullopt;
    }
    double alpha = ss / st, s = std::sqrt(3 * (1 - alpha));
    double rd = 0.5 * alpha * (1 + std::exp(-4.0 / 3.0 * k * s)) * std::exp(-s);
    double l_d = 1 / std::sqrt(3 * sa * st);
    double d = l_d / (3.5 + 100 * std::pow(rd - 0.33, 4));
    if (!(d > 0) || !std::isfinite(d)) {
      *why = fmt::format("channel {} gives no finite radius (d = {})", c, d);
      return std::nullopt;
    }
    fit.albedo[c] = float(rd);
    fit.radius[c] = float(d);
  }
  return fit;
}

}  // namespace bdlc
