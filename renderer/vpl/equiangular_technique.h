// Single scattering from point and spot lights on the camera ray, sampled
// equiangularly (Kulla & Fajardo 2012) beside free flight.
//
// A path camera → x → point light with x on the camera ray's first medium
// piece has one technique in VPL rendering: the eye path's first VPS at x
// joined to the light's VPL, whose weight is 1 (a delta emitter takes no
// constraint, VplRole). Free flight places x with density p_ff(t); the
// pair's 1/d² then has infinite variance where the ray passes the light
// (the glow of a spot in fog). The equiangular sampler places a second x
// per light with density p_eq(t) ∝ 1/d²; the two are weighed by the
// balance heuristic, p / (p_ff + p_eq), so together they still count the
// path once: the free-flight VPS's pair takes p_ff / (p_ff + p_eq)
// (PairWeight), the equiangular vertex the rest. For a spot, the
// equiangular vertex is drawn on the part of the piece its cone lights
// (any interval keeps the sum unbiased: outside it free flight takes all).
// Only where p_ff is a function of t alone (homogeneous media:
// HomogeneousMedium::FlightDensity).
#pragma once

#include <vector>

#include "renderer/core/render_counters.h"
#include "renderer/core/rng.h"
#include "renderer/scene/scene.h"
#include "renderer/vpl/vpl.h"
#include "renderer/vpl/vpl_terms.h"

namespace bdlc {

// Whether the equiangular technique applies to an eye path starting in
// `medium`, and so whether its first VPS on the first piece is tagged.
bool EquiangularApplies(const Scene& scene, int medium);

// The free-flight VPS's share of its pair with a point or spot light VPL:
// p_ff / (p_ff + p_eq) for a tagged VPS (Vps::segment_t ≥ 0), else 1.
float EquiangularFlightShare(const Scene& scene, const Vps& vps, const Vpl& vpl);

// The indices of the VPLs that are point or spot lights (one per light).
std::vector<uint32_t> PointLightVpls(const VplSet& vpls);

// The technique's estimate for the camera ray `ray` (unit direction) in
// `medium` with throughput `beta`: one equiangular vertex per point light,
// its own random numbers from `sampler`. 0 where it does not apply.
Color EquiangularTechnique(const Scene& scene, const VplSet& vpls, const std::vector<uint32_t>& lights,
                           const Ray& ray, int medium, const Color& beta, const WeightSettings& weights,
                           Sampler& sampler, RenderCounters* counters);

}  // namespace bdlc
