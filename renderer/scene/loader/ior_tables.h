// Named refractive indices and conductor presets accepted by Mitsuba scenes.
#pragma once

#include <optional>
#include <string>

#include "renderer/materials/conductor.h"

namespace bdlc {

// Mitsuba's table of dielectric indices ("bk7", "water", "air", ...).
std::optional<float> LookupIor(const std::string& name);
// Conductor eta/k in linear RGB for Mitsuba's material names; "none" is a
// perfect mirror.
std::optional<ConductorIor> LookupConductor(const std::string& name);
// Comma-separated list of the conductor names, for error messages.
std::string ConductorNames();

}  // namespace bdlc
