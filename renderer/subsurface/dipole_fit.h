// Mitsuba 0.6's `dipole` subsurface model as our profile (an
// approximation, not a reproduction of Mitsuba's dipole): per channel,
// from the reduced scattering σ_s' = σ_s (1 − g), the absorption σ_a and the
// relative index η,
//   albedo A = R_d, the classical dipole's total diffuse reflectance
//     (Jensen et al. 2001): α' = σ_s'/σ_t', s = √(3(1 − α')),
//     R_d = (α'/2)(1 + e^{−(4/3)·K·s}) e^{−s}, K = (1 + F_dr)/(1 − F_dr),
//     F_dr the hemispherical Fresnel reflectance seen from inside (1/η);
//   Burley radius d = ℓ_d / (3.5 + 100 (A − 0.33)⁴), ℓ_d = 1/σ_tr the
//     diffuse mean free path, σ_tr = √(3 σ_a σ_t') — Christensen and
//     Burley's fit of their profile to the diffuse mean free path.
// So the flat surface's total reflectance and the profile's reach are the
// dipole's; the profile's shape is Burley's.
#pragma once

#include <optional>
#include <string>

#include "renderer/core/vec.h"

namespace bdlc {

struct DipoleFit {
  Color albedo;  // R_d per channel
  Color radius;  // Burley's d per channel
};

// nullopt (with the reason in *why) where no finite, positive profile
// exists: a channel without absorption (light never dies: d = ∞) or
// without extinction.
std::optional<DipoleFit> FitBurleyToDipole(const Color& sigma_s_reduced, const Color& sigma_a, float eta,
                                           std::string* why);

}  // namespace bdlc
