#include "renderer/media/heterogeneous_medium.h"

#include <cmath>

namespace bdlc {

HeterogeneousMedium::HeterogeneousMedium(std::shared_ptr<const GridVolume> density,
                                         std::shared_ptr<const Volume> albedo, float scale,
                                         std::unique_ptr<PhaseFunction> phase,
                                         float majorant_scale,
                                         std::shared_ptr<const Volume> orientation,
                                         std::shared_ptr<const GridVolume> sggx)
    : Medium(std::move(phase)),
      density_(std::move(density)),
      albedo_(std::move(albedo)),
      scale_(scale),
      orientation_(std::move(orientation)),
      fiber_(dynamic_cast<const FiberPhase*>(&this->phase())),
      sggx_(std::move(sggx)),
      majorant_(*density_, scale * majorant_scale * AreaBound()) {}

float HeterogeneousMedium::AreaBound() const {
  // The largest projected area the extinction is multiplied by (1: none).
  if (fiber_) return 2 * fiber_->SigmaAcross() * (1 + 1e-4f);
  if (!sggx_) return 1;
  float worst = 0;
  const VoxelGrid& g = sggx_->grid();
  for (size_t v = 0; v < g.voxels(); ++v) worst = std::max(worst, SggxPhase::MaxEigenvalueBound(&g.data[6 * v]));
  return std::sqrt(worst) * (1 + 1e-4f);
}

MediumSample HeterogeneousMedium::SampleDistance(const Vec3& o, const Vec3& d, float length,
                                                 Sampler& sampler) const {
  MediumSample s;
  s.t = length;
  s.weight = Color(1);
  majorant_.Walk(o, d, length, [&](float t0, float t1, float sigma_bar) {
    if (!(sigma_bar > 0)) return true;
    for (float t = t0;;) {
      t -= std::log1p(-sampler.Next1D()) / sigma_bar;
      if (!(t < t1)) return true;  // past the cell: start afresh in the next
      Vec3 p = o + d * t;
      float sigma_t = SigmaT(p, d);
      if (sampler.Next1D() * sigma_bar < sigma_t) {
        // A real collision: the albedo is the weight (σ_s/σ_t).
        s.scattered = true;
        s.t = t;
        s.weight = albedo_->LookupColor(p);
        s.sigma_s = s.weight * sigma_t;
        if (fiber_) s.phase_ctx.fiber = orientation_->LookupDirection(p);
        if (sggx_) sggx_->LookupChannels(p, s.phase_ctx.sggx);
        return false;
      }
    }
  });
  return s;
}

Color HeterogeneousMedium::Transmittance(const Vec3& o, const Vec3& d, float length,
                                         Sampler& sampler) const {
  float tr = 1;
  majorant_.Walk(o, d, length, [&](float t0, float t1, float sigma_bar) {
    if (!(sigma_bar > 0)) return true;
    for (float t = t0;;) {
      t -= std::log1p(-sampler.Next1D()) / sigma_bar;
      if (!(t < t1)) return true;
      float null = std::max(0.f, 1 - SigmaT(o + d * t, d) / sigma_bar);
      if (tr >= 0.1f) {
        tr *= null;  // ratio tracking
      } else if (sampler.Next1D() >= null) {
        tr = 0;  // delta tracking from here: survive with the null probability
      }
      if (tr == 0) return false;
    }
  });
  return Color(tr);
}

}  // namespace bdlc
