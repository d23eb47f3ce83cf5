// The participating-medium interface.
//
// Contract, once for every medium (MEDIA.md §1–§2):
// - A medium is queried along a ray segment: origin, unit direction and
//   length (infinity allowed), all in world space and scene units. It knows
//   nothing of surfaces; the caller gives the distance to the next one.
// - SampleDistance() draws a free flight. The result is a medium vertex at
//   t < length (scattered) or passes the whole segment; its weight
//   multiplies the path throughput, so that weight · [what follows] is an
//   unbiased estimate (RGB: one-sample balance over the channels). Albedo
//   is applied as weight, never by ending the path.
// - Transmittance() is an unbiased estimate of e^{−∫σ_t}, per channel and
//   always in [0, 1] (the clamp of ALGORITHM.md §4 needs τ̂ ≤ τ_w ≤ 1).
// - WeightTransmittance() is the deterministic τ_w the bidirectional
//   weights use: exact for homogeneous media, 1 for grids (MEDIA.md §4).
// - Random numbers come from the caller's Sampler, so results follow the
//   frame's seeding.
#pragma once

#include <memory>
#include <utility>

#include "renderer/core/rng.h"
#include "renderer/core/vec.h"
#include "renderer/media/phase_function.h"

namespace bdlc {

struct MediumSample {
  bool scattered = false;
  float t = 0;      // distance of the medium vertex; the segment's length when passed
  Color weight;     // multiplies the path throughput
  Color sigma_s;    // scattering coefficient at the vertex (scattered only)
  PhaseContext phase_ctx;  // the phase function's parameters there
  // Density of t (scattered) or probability of passing the segment, for
  // bidirectional MIS; exact for homogeneous media, 1 where none is known.
  float pdf = 1;
};

class Medium {
 public:
  virtual ~Medium() = default;

  virtual MediumSample SampleDistance(const Vec3& o, const Vec3& d, float length,
                                      Sampler& sampler) const = 0;
  virtual Color Transmittance(const Vec3& o, const Vec3& d, float length,
                              Sampler& sampler) const = 0;
  virtual Color WeightTransmittance(const Vec3& o, const Vec3& d, float length) const = 0;
  // Whether WeightTransmittance can be below 1 anywhere (false for grids).
  virtual bool AttenuatesWeights() const = 0;

  const PhaseFunction& phase() const { return *phase_; }

 protected:
  explicit Medium(std::unique_ptr<PhaseFunction> phase) : phase_(std::move(phase)) {}

 private:
  std::unique_ptr<PhaseFunction> phase_;
};

}  // namespace bdlc
