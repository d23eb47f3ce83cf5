#include "renderer/integrators/bdpt_weights.h"

#include <cmath>

namespace bdlc {

double BalanceWeight(std::span<const StrategyVertex> path, int s, bool emitter_hittable) {
  int k = int(path.size());
  auto usable = [&](int sp) {
    return sp == 0 ? emitter_hittable
                   : path[sp - 1].connectable && path[sp].connectable && !path[sp].subsurface_before;
  };
  double sum = 1;  // p_s / p_s
  // Moving x_{s'−1} to the light subpath: p_{s'} / p_{s'−1} = pdf_light / pdf_eye.
  double r = 1;
  for (int sp = s + 1; sp <= k - 1; ++sp) {
    const StrategyVertex& v = path[sp - 1];
    r *= v.pdf_light / v.pdf_eye;
    if (usable(sp)) sum += r;
  }
  // Moving x_{s'} to the eye subpath: p_{s'} / p_{s'+1} = pdf_eye / pdf_light.
  r = 1;
  for (int sp = s - 1; sp >= 0; --sp) {
    const StrategyVertex& v = path[sp];
    r *= v.pdf_eye / v.pdf_light;
    if (usable(sp)) sum += r;
  }
  // The denominators are this strategy's own densities, positive for a path
  // it sampled unless they underflowed; a sum overflowing to ∞ (or 0/0 from
  // an underflow) means this strategy's share of the path is nil.
  return std::isfinite(sum) ? 1 / sum : 0;
}

}  // namespace bdlc
