// The balance heuristic over bidirectional path tracing's strategies
// (Veach 1997, §10.2), from the two densities of each vertex of a path.
//
// A path of k vertices x_0 (on a light) … x_{k−1} (the camera's first hit),
// the camera left out, is sampled by strategy s when x_0 … x_{s−1} come from
// a light subpath and x_s … x_{k−1} from an eye subpath. Its density is
// p_s = Π_{i<s} pdf_light(x_i) · Π_{i≥s} pdf_eye(x_i), and the balance
// heuristic's weight is p_s / Σ_{s'} p_{s'}, computed as 1 / Σ p_{s'}/p_s
// by the ratios of neighbouring strategies, so no density is ever formed.
#pragma once

#include <span>

namespace bdlc {

struct StrategyVertex {
  // Area densities [1/m²] of sampling this vertex from the light's side and
  // from the camera's (solid angle [1/sr] for a vertex at infinity). A
  // vertex sampled through a delta neighbour holds 1 for that side: the
  // delta distribution is the same whichever strategy makes the path, so
  // it cancels from every ratio (Veach §10.3.5). A true 0 stays 0.
  double pdf_light = 0, pdf_eye = 0;
  // A connection may end here: not a vertex the path scatters at through a
  // delta lobe. x_0 always is: a point light can be sampled from the eye.
  bool connectable = true;
  // x_{i−1} and x_i are joined by a subsurface segment (ALGORITHM.md §6):
  // the subpaths are never joined across one, so the strategy that would
  // is not among those that sample the path.
  bool subsurface_before = false;
};

// The weight of strategy `s` of `path`, among the strategies s' ∈ [0, k−1]
// that can sample it: s' = 0 (the eye subpath reaches the emitter) only if
// `emitter_hittable` (not a point, spot or directional light); s' ≥ 1 if
// x_{s'−1} and x_{s'} are connectable and not joined by a subsurface
// segment. s' = k, the light subpath connected
// to the camera, is not among them (BidirPathTracer says why). 0 when some
// other strategy's density is infinite against this one's.
double BalanceWeight(std::span<const StrategyVertex> path, int s, bool emitter_hittable);

}  // namespace bdlc
