// VPLs where the camera looks: importance-based acceptance (Georgiev and
// Slusallek, "Simple and Robust Iterative Importance Sampling of Virtual
// Point Lights", Eurographics 2010) — our extension beyond the paper.
//
// In an interior lit through windows most light paths end outside, and the
// VPLs on the house's outer walls light nothing the camera sees; unseen,
// they still weigh in every cluster bound (which knows no visibility) and
// swell the cuts. Each candidate VPL is kept with probability
//   p = clamp(Φ / Φ̄, p_min, 1),
// Φ its estimated contribution to a set of sensor points (the first
// non-delta hits of camera rays through pixels spread over the image) and
// Φ̄ the mean over a pilot batch of candidates; a kept VPL's intensity is
// divided by p. The VPL estimator stays unbiased: every VPL keeps p > 0.
//
// Φ is the luminance of M·T·D·I with visibility at `tests` of the sensor
// points chosen at random for each candidate (T bounded near the points).
// Random numbers come from (seed, light path, vertex): deterministic.
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/core/rng.h"
#include "renderer/scene/scene.h"
#include "renderer/vpl/vpl.h"
#include "renderer/vpl/vpl_terms.h"

namespace bdlc {

struct VplAcceptanceSettings {
  int sensors = 256;    // sensor points
  int tests = 16;       // of them, tested per candidate
  float p_min = 0.01f;  // the least probability of keeping a candidate
};

class VplAcceptance {
 public:
  VplAcceptance(const Scene& scene, uint64_t seed, const VplAcceptanceSettings& s = {});

  // No sensor point: the camera sees nothing that scatters light.
  bool empty() const { return sensors_.empty(); }

  // Φ of a candidate (its intensity as traced, before the 1/paths).
  double Contribution(const Vpl& v, Sampler& sampler) const;

  // The probability of keeping a candidate of contribution `phi`, once the
  // pilot's mean is set.
  void SetMean(double mean) { mean_ = mean; }
  double mean() const { return mean_; }
  float Probability(double phi) const;

 private:
  const Scene& scene_;
  VplAcceptanceSettings s_;
  std::vector<Vps> sensors_;
  float max_inv_d2_;  // bound on T near a sensor point
  double mean_ = 0;
};

}  // namespace bdlc
