// A microfacet distribution whose roughness may vary over the surface:
// Mitsuba's `alpha` (or `alpha_u`, `alpha_v`) given as textures, read as
// their channels' mean at the point. Every evaluation, sample and bound of
// a rough material asks for the distribution at its BsdfContext, so a VPS
// or VPL bounds its material by the roughness at its own point.
#pragma once

#include "renderer/materials/bsdf.h"
#include "renderer/materials/microfacet.h"
#include "renderer/textures/texture.h"

namespace bdlc {

class Roughness {
 public:
  Roughness(Microfacet fixed) : fixed_(fixed) {}  // NOLINT: a fixed roughness converts
  // Textured: alpha_u and alpha_v (the same texture for isotropic).
  Roughness(MicrofacetType type, TextureRef alpha_u, TextureRef alpha_v)
      : fixed_(type, 0.1f, 0.1f), alpha_u_(std::move(alpha_u)), alpha_v_(std::move(alpha_v)) {}

  Microfacet At(const BsdfContext& ctx) const {
    if (!alpha_u_) return fixed_;
    TexCoord tc = ctx.tex();
    return Microfacet(fixed_.type(), alpha_u_->Eval(tc).Average(), alpha_v_->Eval(tc).Average());
  }

 private:
  Microfacet fixed_;
  TextureRef alpha_u_, alpha_v_;
};

}  // namespace bdlc
