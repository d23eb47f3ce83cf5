// The weights of bidirectional lightcuts (ALGORITHM.md §4, §4b): how much
// of a path each technique — a VPS at eye vertex v_j joined to a VPL at
// v_{j+1} — takes, so that the weights along any path sum to at most one.
//
//   w_j = max(0, min(w^E_j, w^C_j, w^D_j, w^μ_j))                     (4)
//   w^E_j = 1 − Σ_{i<j} w_i,  w^C_j = min(C_clamp / (M_j T_j D_{j+1}), 1)
//   (not for delta emitters), w^D_j = min(C_D / D_{j+1}, 1) (not for VPLs on
//   emitters),  w^μ_j = μ_j − Σ_{i<j} w_i
//   Θ_j = Σ_{i<j} sqrt(1/(π M_i)),  Γ_j = ∞ if Θ_j < sqrt(1/(π C_M)) else C_μ
//   F_i = min(Γ_i/D_i, Γ_i/M_i, 1),  P_j = ∏_{i≤j} F_i,  μ_j = min(Γ_j/D_{j+1}, 1) P_j
//
// M and D are the material and directionality terms at the path's own
// directions (vpl_terms.h), T = τ/d² of the segment. Delta vertices have
// M = D = ∞ and follow the conventions of §3 (coded, not left to IEEE ∞/∞).
// Weights are deterministic functions of the path: no pdfs, S or I.
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/core/vec.h"  // kInfinity

namespace bdlc {

// What the VPL at the end of a segment is, for the constraints that apply.
enum class VplRole : uint8_t {
  kScattering,    // a light path's scattering vertex: w^C and w^D
  kEmitter,       // a sample of an area or environment light: w^C only
  // A point, spot or directional light: no w^C, no w^D, no VPL factor in
  // μ (VplFactor). Its VPL is the light itself, not a sample of it (one per
  // light, MergeDeltaEmitterVpls), so it carries none of the VPL pass's
  // noise that w^C exists to hide (Walter et al. 2012 §4 (2)); and no
  // other technique can take what a constraint removes, as no eye path
  // reaches a delta light: the clamp lost the spot's glow in fog and two
  // thirds of the cloth's direct light. Our choice; the pair is then
  // next-event estimation, unbiased, with its known variance as d → 0.
  kDeltaEmitter,
};

struct WeightSettings {
  double c_clamp = kInfinity;  // L_a / (800 I_avg)
  double c_d = 1;              // diffuse-VPL constant
  double c_mu = 1;             // Γ of an incoherent eye subpath (≤ c_d)
  double c_m = 100;            // gloss sharp enough to trust recursive eye tracing
  bool kollig_keller = false;  // bdlc-kk: μ ≡ 1 (∏(1 − w_i) never binds, §4), so Γ ≡ ∞
};

// One vertex's share of Θ: sqrt(1/(π M)); 0 at a delta vertex (M = ∞), ∞ for M = 0.
double ThetaStep(double m);
// Γ from Θ (∞ for bdlc-kk, which has no μ).
double Gamma(double theta, const WeightSettings& s);
// F = min(Γ/D, Γ/M, 1), with a delta vertex's (D or M = ∞) factor 1 if Γ = ∞, else 0.
double MuFactor(double gamma, double d, double m);
// min(Γ / D_{j+1}, 1): the VPL's factor of μ_j.
double VplFactor(double gamma, double d_next);
// The same for a VPL of this role: 1 for a delta emitter. The factor makes
// μ non-increasing along a path that goes on from v_{j+1} (F_{j+1} ≤ it)
// and leaves a sharp VPL to the next eye vertex; at a delta light no path
// goes on and no eye vertex can take it (as w^D, ALGORITHM.md §4 item 3).
double VplFactor(double gamma, double d_next, VplRole vpl);

// Eq. 4 for one segment: `sum_before` = Σ_{i<j} w_i, `mu` = μ_j.
double SegmentWeight(double sum_before, double mu, double m, double t, double d_next,
                     VplRole vpl, const WeightSettings& s);

// What a VPS at v_j keeps of its eye path for its weights (§4b).
struct VpsWeightState {
  bool first = true;            // j = 1: no earlier segment
  bool prev_delta = false;      // v_{j−1} is a delta vertex (its segment has weight 0)
  double gamma_prev = kInfinity, gamma = kInfinity;  // Γ_{j−1}, Γ_j
  double p_prev = 1;            // P_{j−1}
  double sum_before_prev = 0;   // Σ_{i≤j−2} w_i
  double m_prev = 0, t_prev = 0;  // M_{j−1} (at ψ_{j−1}), T_{j−1,j}
  double theta = 0;             // Θ_j

  // The state of the VPS at v_{j+1} when the eye path goes on from v_j
  // along ψ_j, with M_j, D_j at ψ_j (∞ for a delta v_j) and T_{j,j+1};
  // `w_prev` is the now fixed w_{j−1}.
  VpsWeightState Next(double m, double d, double t, bool delta, double w_prev,
                      const WeightSettings& s) const;

  // Whether every weight from this VPS on (its own and those of every VPS
  // further along the eye path) is provably 0, whatever the direction to
  // its VPLs: then neither the VPS nor the rest of the subpath is made.
  // `d_max` bounds D_j over all directions (exact for a Lambertian v_j;
  // infinity when unknown). ALGORITHM.md §4 "Pruning", made exact over D_j
  // and extended by the bound P_j ≤ min(Γ_j/D_j, 1) P_{j−1} (see the code).
  bool Prunable(double d_max, const WeightSettings& s) const;

  // w_{j−1} once D_j is known (0 for the first VPS or after a delta vertex);
  // `on_emitter`: v_j is on an emitter (no w^D, as for its VPL).
  double PrevWeight(double d, const WeightSettings& s, bool on_emitter = false) const;
  // The weight of the emission technique at v_j (ours: the paper has none,
  // w_0 = 0): an eye path that reaches an emitter after a non-delta vertex
  // takes what every earlier technique left of the path, within the μ
  // budget an eye subpath ending here would have, min(Γ_j / D_j, 1) P_{j−1}
  // (bdlc-kk: within 1). `d` = the emitter's D_j toward v_{j−1}. So the
  // clamped remainder of a light seen in sharp gloss is rendered instead
  // of lost, and after a diffuse vertex it is 0 unless clamping left some.
  double EmissionWeight(double d, const WeightSettings& s) const;
  // An upper bound of Σ_{i≥j−1} w_i, what the techniques from the previous
  // one on can still take: P_{j−1} − Σ_{i≤j−2} w_i (1 for the first VPS).
  double Budget() const { return p_prev - sum_before_prev; }
  // The weight folded into a bound m̂ of M_j (ALGORITHM.md §5): w_j ≤ μ_j
  // gives w_j M_j D_{j+1} ≤ P_{j−1} min(M_j, Γ_j) min(D_{j+1}, C_D), as
  // F_j M_j ≤ min(M_j, Γ_j) and Γ_j ≤ C_μ ≤ C_D. m̂ itself while Γ_j = ∞.
  double FoldMaterialBound(double m_hat) const {
    if (gamma == kInfinity) return m_hat;  // then P_{j−1} = 1
    return p_prev * (m_hat < gamma ? m_hat : gamma);
  }
};

// The technique's weights for one pair: w_{j−1} recomputed with D_j, and w_j.
struct PairWeights {
  double w_prev = 0, w = 0;
};
// `m`, `d`: M_j and D_j at ψ_j (direction v_j → v_{j+1}); `d_next`: the
// VPL's D_{j+1} toward v_j; `t`: T_{j,j+1}.
PairWeights WeighPair(const VpsWeightState& vps, double m, double d, double d_next, double t,
                      VplRole vpl, bool vpl_delta, const WeightSettings& s);

// A whole path v_1 … v_ℓ (camera excluded), all in one loop: the reference
// the techniques are tested against. `m`, `d`, `delta` per vertex (the last
// is the light: only its d and `light` are used); `t[i]` = T of the segment
// v_{i+1} → v_{i+2}. Returns w_1 … w_{ℓ−1}.
std::vector<double> PathWeights(const std::vector<double>& m, const std::vector<double>& d,
                                const std::vector<bool>& delta, const std::vector<double>& t,
                                VplRole light, const WeightSettings& s);

}  // namespace bdlc
