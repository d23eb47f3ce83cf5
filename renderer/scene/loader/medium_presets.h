// Measured scattering coefficients of real materials, the presets of
// Mitsuba 0.6's `material` parameter on media. The figures are the
// authors' measurements: Jensen, Marschner, Levoy and Hanrahan, "A
// Practical Model for Subsurface Light Transport" (SIGGRAPH 2001), and
// Narasimhan, Gupta, Donner, Ramamoorthi, Nayar and Jensen, "Acquiring
// Scattering Properties of Participating Media by Dilution" (SIGGRAPH
// 2006), in the per-millimetre units of those papers' tables; Mitsuba 0.6
// multiplies them by 100 (its manual and code disagree on units; MEDIA.md
// follows the code, so do we).
#pragma once

#include <optional>
#include <string>

#include "renderer/core/vec.h"

namespace bdlc {

struct MediumPreset {
  const char* name;
  Color sigma_s, sigma_a;  // as tabulated (before Mitsuba's ×100)
  Color g;
  float eta;
};

// Case-insensitive lookup by name ("Skin1", "skin1", "Regular Milk", ...).
std::optional<MediumPreset> FindMediumPreset(const std::string& name);
// Every name, comma-separated, for error messages.
std::string MediumPresetNames();

}  // namespace bdlc
