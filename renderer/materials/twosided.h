// Makes a reflection-only BSDF two-sided: directions below the surface are
// mirrored to the front, optionally with a different BSDF for the back.
#pragma once

#include <memory>

#include "renderer/materials/bsdf.h"

namespace bdlc {

class TwoSided final : public Bsdf {
 public:
  TwoSided(std::shared_ptr<const Bsdf> front, std::shared_ptr<const Bsdf> back);
  Color Eval(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const override;
  float Pdf(const Vec3& wo, const Vec3& wi, const BsdfContext& ctx) const override;
  std::optional<BsdfSample> Sample(const Vec3& wo, float u_lobe, Vec2 u,
                                   const BsdfContext& ctx) const override;
  Color Albedo(const Vec3& wo, const BsdfContext& ctx) const override;
  float MaxEvalOverCone(const Vec3& wo, const Cone& cone,
                        const BsdfContext& ctx) const override;
  std::optional<LobeBound> BoundingLobe(const Vec3& wo, const BsdfContext& ctx) const override;

 private:
  std::shared_ptr<const Bsdf> front_, back_;
};

}  // namespace bdlc
