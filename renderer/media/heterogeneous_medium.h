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
//
// With a Gaussian fiber phase (Mitsuba 0.6's `microflake`) and an
// `orientation` volume the extinction depends on direction:
// σ_t(x, ω) = scale · density(x) · 2σ(|ω·t(x)|), 0 where t(x) is zero, and
// the majorant is taken at the largest projected area, ω ⟂ t. With an SGGX
// phase (Mitsuba 3's `sggx`) and a 6-channel grid of matrices S:
// σ_t(x, ω) = scale · density(x) · √(ωᵀS(x)ω), the majorant widened by
// the square root of the largest eigenvalue bound over the grid.
#pragma once

#include <memory>

#include "renderer/media/fiber_phase.h"
#include "renderer/media/grid_volume.h"
#include "renderer/media/majorant_grid.h"
#include "renderer/media/medium.h"
#include "renderer/media/sggx_phase.h"
#include "renderer/media/volume.h"

namespace bdlc {

class HeterogeneousMedium final : public Medium {
 public:
  // `majorant_scale` ≥ 1 multiplies every bound: only more null
  // collisions, never a different expectation (tests use it to show that).
  // `orientation` is required with a FiberPhase, `sggx` (6 channels) with
  // an SggxPhase; neither otherwise.
  HeterogeneousMedium(std::shared_ptr<const GridVolume> density,
                      std::shared_ptr<const Volume> albedo, float scale,
                      std::unique_ptr<PhaseFunction> phase, float majorant_scale = 1,
                      std::shared_ptr<const Volume> orientation = nullptr,
                      std::shared_ptr<const GridVolume> sggx = nullptr);

  // σ_t at p, for light travelling along ±d (unit).
  float SigmaT(const Vec3& p, const Vec3& d) const {
    float sigma = scale_ * density_->Lookup(p);
    if (!(sigma > 0)) return sigma;
    if (sggx_) {
      float s[6];
      sggx_->LookupChannels(p, s);
      return sigma * SggxPhase::ProjectedArea(s, d);
    }
    if (!fiber_) return sigma;
    Vec3 t = orientation_->LookupDirection(p);
    return LengthSquared(t) > 0 ? sigma * 2 * fiber_->Sigma(std::abs(Dot(d, t))) : 0.f;
  }
  // Isotropic media only (no direction to take the projected area along).
  float SigmaT(const Vec3& p) const { return SigmaT(p, Vec3(0, 0, 1)); }
  const MajorantGrid& majorant() const { return majorant_; }

  MediumSample SampleDistance(const Vec3& o, const Vec3& d, float length,
                              Sampler& sampler) const override;
  Color Transmittance(const Vec3& o, const Vec3& d, float length,
                      Sampler& sampler) const override;
  // 1: the weights' τ_w counts grids as clear (MEDIA.md §4).
  Color WeightTransmittance(const Vec3&, const Vec3&, float) const override { return Color(1); }
  bool AttenuatesWeights() const override { return false; }

 private:
  float AreaBound() const;  // for the majorant; needs fiber_ and sggx_ set

  std::shared_ptr<const GridVolume> density_;
  std::shared_ptr<const Volume> albedo_;
  float scale_;
  std::shared_ptr<const Volume> orientation_;
  const FiberPhase* fiber_ = nullptr;  // the phase, when it is a fiber
  std::shared_ptr<const GridVolume> sggx_;  // S per point, with an SGGX phase
  MajorantGrid majorant_;
};

}  // namespace bdlc
