// A grid medium (Mitsuba 0.6's `heterogeneous`; MEDIA.md §1–§2):
// σ_t(x) = scale · density(x), σ_s(x) = albedo(x) · σ_t(x), confined to the
// density grid's box. Free flights by delta (Woodcock) tracking and
// transmittance by ratio tracking, both over a majorant grid walked by DDA
// with a fresh exponential step per cell (memorylessness). Ratio tracking
// switches to delta tracking once its estimate falls below 0.1: the switch
// depends only on the past, so the estimate stays unbiased and in [0, 1]
// and dense segments end early (our choice; pbrt's Russian roulette could
// exceed 1, which the clamp of ALGORITHM.md §4 cannot have).
// Scalar σ_t only: an RGB σ_t grid needs spectral tracking (MEDIA.md §2).
#pragma once

#include <memory>

#include "renderer/media/grid_volume.h"
#include "renderer/media/majorant_grid.h"
#include "renderer/media/medium.h"
#include "renderer/media/volume.h"

namespace bdlc {

class HeterogeneousMedium final : public Medium {
 public:
  // `majorant_scale` ≥ 1 multiplies every bound: only more null
  // collisions, never a different expectation (tests use it to show that).
  HeterogeneousMedium(std::shared_ptr<const GridVolume> density,
                      std::shared_ptr<const Volume> albedo, float scale,
                      std::unique_ptr<PhaseFunction> phase, float majorant_scale = 1);

  float SigmaT(const Vec3& p) const { return scale_ * density_->Lookup(p); }
  const MajorantGrid& majorant() const { return majorant_; }

  MediumSample SampleDistance(const Vec3& o, const Vec3& d, float length,
                              Sampler& sampler) const override;
  Color Transmittance(const Vec3& o, const Vec3& d, float length,
                      Sampler& sampler) const override;
  // 1: the weights' τ_w counts grids as clear (MEDIA.md §4).
  Color WeightTransmittance(const Vec3&, const Vec3&, float) const override { return Color(1); }

 private:
  std::shared_ptr<const GridVolume> density_;
  std::shared_ptr<const Volume> albedo_;
  float scale_;
  MajorantGrid majorant_;
};

}  // namespace bdlc
