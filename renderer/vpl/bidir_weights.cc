#include "renderer/vpl/bidir_weights.h"

#include <algorithm>
#include <cmath>

namespace bdlc {
namespace {

constexpr double kPiD = 3.14159265358979323846;

// Γ / x with Γ = ∞ or x = 0 coded: ∞ / anything finite = ∞, Γ / 0 = ∞.
double Ratio(double gamma, double x) {
  if (std::isinf(gamma) || x <= 0) return kInfinity;
  return gamma / x;
}

}  // namespace

double ThetaStep(double m) {
  if (std::isinf(m)) return 0;
  if (m <= 0) return kInfinity;
  return std::sqrt(1 / (kPiD * m));
}

double Gamma(double theta, const WeightSettings& s) {
  if (s.kollig_keller) return kInfinity;
  return theta < std::sqrt(1 / (kPiD * s.c_m)) ? kInfinity : s.c_mu;
}

double MuFactor(double gamma, double d, double m) {
  if (std::isinf(d) || std::isinf(m)) return std::isinf(gamma) ? 1 : 0;
  return std::min({Ratio(gamma, d), Ratio(gamma, m), 1.0});
}

double VplFactor(double gamma, double d_next) {
  if (std::isinf(d_next)) return std::isinf(gamma) ? 1 : 0;
  return std::min(Ratio(gamma, d_next), 1.0);
}

double VplFactor(double gamma, double d_next, VplRole vpl) {
  return vpl == VplRole::kDeltaEmitter ? 1 : VplFactor(gamma, d_next);
}

double SegmentWeight(double sum_before, double mu, double m, double t, double d_next,
                     VplRole vpl, const WeightSettings& s) {
  if (std::isinf(m) || std::isinf(d_next)) return 0;  // a segment ending on a delta vertex
  double w = 1 - sum_before;  // w^E
  double mtd = m * t * d_next;
  if (vpl != VplRole::kDeltaEmitter && mtd > 0) w = std::min(w, std::min(s.c_clamp / mtd, 1.0));  // w^C
  if (vpl == VplRole::kScattering && d_next > 0) w = std::min(w, std::min(s.c_d / d_next, 1.0));  // w^D
  if (!s.kollig_keller) w = std::min(w, mu - sum_before);  // w^μ
  return std::max(0.0, w);
}

VpsWeightState VpsWeightState::Next(double m, double d, double t, bool delta, double w_prev,
                                    const WeightSettings& s) const {
  VpsWeightState n;
  n.first = false;
  n.prev_delta = delta;
  n.gamma_prev = gamma;
  n.p_prev = p_prev * MuFactor(gamma, d, m);
  n.sum_before_prev = sum_before_prev + w_prev;
  n.m_prev = m;
  n.t_prev = t;
  n.theta = theta + ThetaStep(m);
  n.gamma = Gamma(n.theta, s);
  return n;
}

bool VpsWeightState::Prunable(double d_max, const WeightSettings& s) const {
  if (first) return false;
  double k = p_prev, spent = sum_before_prev;
  if (k <= spent) return true;   // the μ budget is spent
  if (prev_delta) return false;  // w_{j−1} = 0 takes nothing of it
  // Every later weight w_p (p ≥ j) is ≤ μ_p − Σ_{i<p} w_i ≤ P_j − Σ_{i≤j−1} w_i,
  // and P_j ≤ min(Γ_j / D_j, 1) P_{j−1} (F_j's D factor; for bdlc-kk Γ = ∞,
  // and w^E gives the same with P = 1). So the subpath stops iff
  //   g(D) = min(Γ_j / D, 1) K − Σ' − w_{j−1}(D) ≤ 0   for every D in (0, d_max],
  // w_{j−1}(D) computed by the very function the pairs use. Each term of g
  // is α / D + β on the intervals between the crossings of its min and max
  // pieces, so g is monotone there: its supremum is at a crossing or at
  // d_max (g(0+) = 0). This holds ALGORITHM.md §4's four cases and more:
  // a glossy vertex after an unclamped diffuse one (Γ_j finite) is pruned.
  double a = m_prev * t_prev > 0 ? s.c_clamp / (m_prev * t_prev) : kInfinity;
  double g_prev = gamma_prev * k;
  // The pieces α / D + β of each group; crossings of a group are candidates.
  const double first_group[][2] = {{gamma * k, 0}, {0, k}};
  const double prev_group[][2] = {{0, 1 - spent}, {a, 0},      {0, 1}, {s.c_d, 0},
                                  {g_prev, -spent}, {0, k - spent}, {0, 0}};
  double candidates[32];
  int n = 0;
  auto cross = [&](const double (*group)[2], int size) {
    for (int x = 0; x < size; ++x)
      for (int y = x + 1; y < size; ++y) {
        double da = group[x][0] - group[y][0], db = group[y][1] - group[x][1];
        if (std::isnan(da) || db == 0) continue;
        double d = da / db;
        if (d > 0 && d < d_max && std::isfinite(d)) candidates[n++] = d;
      }
  };
  cross(first_group, 2);
  cross(prev_group, 7);
  auto g = [&](double d) { return VplFactor(gamma, d) * k - spent - PrevWeight(d, s); };
  if (std::isinf(d_max)) {
    if (std::isinf(gamma)) return false;  // g(∞) = K − Σ' > 0
  } else if (g(d_max) > 0) {
    return false;
  }
  for (int c = 0; c < n; ++c)
    if (g(candidates[c]) > 0) return false;
  return true;
}

double VpsWeightState::PrevWeight(double d, const WeightSettings& s, bool on_emitter) const {
  if (first || prev_delta) return 0;
  return SegmentWeight(sum_before_prev, VplFactor(gamma_prev, d) * p_prev, m_prev, t_prev, d,
                       on_emitter ? VplRole::kEmitter : VplRole::kScattering, s);
}

double VpsWeightState::EmissionWeight(double d, const WeightSettings& s) const {
  if (first) return 1;
  double sum = sum_before_prev + PrevWeight(d, s, true);
  double w = 1 - sum;
  if (!s.kollig_keller) w = std::min(w, VplFactor(gamma, d) * p_prev - sum);
  return std::max(0.0, w);
}

PairWeights WeighPair(const VpsWeightState& v, double m, double d, double d_next, double t,
                      VplRole vpl, bool vpl_delta, const WeightSettings& s) {
  PairWeights p;
  // w_{j−1}: VPS at v_{j−1}, VPL at v_j (an eye vertex, never an emitter).
  p.w_prev = v.PrevWeight(d, s);
  if (vpl_delta || std::isinf(m)) return p;  // no technique ends on a delta vertex
  double sum = v.sum_before_prev + p.w_prev;
  double mu = VplFactor(v.gamma, d_next, vpl) * MuFactor(v.gamma, d, m) * v.p_prev;
  p.w = SegmentWeight(sum, mu, m, t, d_next, vpl, s);
  return p;
}

std::vector<double> PathWeights(const std::vector<double>& m, const std::vector<double>& d,
                                const std::vector<bool>& delta, const std::vector<double>& t,
                                VplRole light, const WeightSettings& s) {
  size_t n = m.size();  // vertices v_1 … v_n; v_n on the light
  std::vector<double> w(n > 0 ? n - 1 : 0);
  double theta = 0, p = 1, sum = 0;
  for (size_t j = 0; j + 1 < n; ++j) {  // segment v_{j+1} → v_{j+2}
    double gamma = Gamma(theta, s);
    double f = MuFactor(gamma, d[j], m[j]);
    bool ends_on_delta = delta[j] || delta[j + 1];
    if (!ends_on_delta) {
      VplRole role = j + 2 == n ? light : VplRole::kScattering;
      double mu = VplFactor(gamma, d[j + 1], role) * f * p;
      w[j] = SegmentWeight(sum, mu, m[j], t[j], d[j + 1], role, s);
    }
    sum += w[j];
    p *= f;
    theta += ThetaStep(m[j]);
  }
  return w;
}

}  // namespace bdlc
