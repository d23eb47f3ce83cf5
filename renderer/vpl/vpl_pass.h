// Pass 1: trace light paths from the scene's lights and keep every non-delta
// vertex as a VPL, including the vertex on the light itself.
//
// Deterministic: path i draws its random numbers from (seed, path i) only,
// and paths are traced in fixed batches whose VPLs are appended in path
// order, so the set is the same for any thread count.
#pragma once

#include <cstdint>

#include "renderer/scene/scene.h"
#include "renderer/vpl/vpl.h"

namespace bdlc {

// Importance-based acceptance (vpl_acceptance.h): off, on, or auto — on
// where at least half of a pilot batch's candidates light none of the
// sensor points they are tested against (most light ends out of view).
enum class VplImportance { kOff, kOn, kAuto };

struct VplPassSettings {
  uint64_t target_vpls = 100000;  // stop after the batch whose kept VPLs reach this count
  uint64_t seed = 0;
  // Mitsuba semantics for the complete paths VPLs create: a VPL at light
  // vertex j lights camera paths of j + 2 segments, so j ≤ max_depth − 2.
  int max_depth = -1;
  int batch = 4096;  // paths per batch (part of the result: fixed, not tuned per machine)
  VplImportance importance = VplImportance::kOff;
};

VplSet TraceVpls(const Scene& scene, const VplPassSettings& settings);

// Per VPL: 0 when its directionality is a Lambertian cosine or isotropic,
// else (a surface VPL on a BSDF with glossy lobes) 1, or 2 when the BSDF
// also transmits (its light may leave on either side), or 1 for a medium
// VPL with an anisotropic phase function, for the light tree.
std::vector<uint8_t> GlossyFlags(const Scene& scene, const VplSet& set);

}  // namespace bdlc
