// Fresnel reflectance for dielectric and conductor interfaces.
#pragma once

#include "renderer/core/math.h"
#include "renderer/core/vec.h"

namespace bdlc {

// Unpolarised reflectance of a dielectric interface with relative index
// eta = η_inside / η_outside. `cos_i` is signed: negative means the incident
// direction is inside. Sets *cos_t (signed opposite to cos_i) when non-null;
// total internal reflection returns 1 with *cos_t = 0.
float FresnelDielectric(float cos_i, float eta, float* cos_t = nullptr);

// Unpolarised reflectance of a conductor with complex index eta + i k
// (relative to the outside medium), for cos_i in [0, 1].
Color FresnelConductor(float cos_i, const Color& eta, const Color& k);

// Hemispherical average 2∫ F(μ) μ dμ of FresnelDielectric for light arriving
// from the side where the relative index is `eta` (numerical integration).
float FresnelDiffuseReflectance(float eta);

}  // namespace bdlc
