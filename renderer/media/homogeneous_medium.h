// A homogeneous medium: constant RGB extinction σ_t and albedo α, so
// σ_s = α σ_t (MEDIA.md §1; Mitsuba's `homogeneous`). Free flights are
// sampled in closed form; with channels that differ, by the balance
// strategy: a channel c chosen uniformly, t = −ln(1 − ξ)/σ_c, and the
// weight divided by the mean over channels of the densities (one-sample
// MIS), as Mitsuba 0.6's default `strategy="balance"`. Transmittance is
// exact.
#pragma once

#include <memory>

#include "renderer/media/medium.h"

namespace bdlc {

class HomogeneousMedium final : public Medium {
 public:
  // σ_t ≥ 0 and 0 ≤ α ≤ 1 per channel (the scene loader checks them).
  HomogeneousMedium(Color sigma_t, Color albedo, std::unique_ptr<PhaseFunction> phase);

  const Color& sigma_t() const { return sigma_t_; }
  const Color& sigma_s() const { return sigma_s_; }

  MediumSample SampleDistance(const Vec3& o, const Vec3& d, float length,
                              Sampler& sampler) const override;
  Color Transmittance(const Vec3& o, const Vec3& d, float length,
                      Sampler& sampler) const override;
  Color WeightTransmittance(const Vec3& o, const Vec3& d, float length) const override;
  bool AttenuatesWeights() const override { return sigma_t_.Max() > 0; }
  // The density with which SampleDistance scatters at t (below the
  // segment's length), for techniques that weigh free flight against
  // another sampler of the same vertex.
  float FlightDensity(float t) const;

  // e^{−σ_t ℓ} per channel, with e^{−0·∞} = 1.
  Color Transmittance(float length) const;

 private:
  Color sigma_t_, sigma_s_;
};

}  // namespace bdlc
