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

double SegmentWeight(double sum_before, double mu, double m, double t, double d_next,
                     bool vpl_on_emitter, const WeightSettings& s) {
  if (std::isinf(m) || std::isinf(d_next)) return 0;  // a segment ending on a delta vertex
  double w = 1 - sum_before;  // w^E
  double mtd = m * t * d_next;
  if (mtd > 0) w = std::min(w, std::min(s.c_clamp / mtd, 1.0));  // w^C
  if (!vpl_on_emitter && d_next > 0) w = std::min(w, std::min(s.c_d / d_next, 1.0));  // w^D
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
  // bdlc-kk has no μ: as Γ = ∞ with the whole budget.
  double gamma = s.kollig_keller ? kInfinity : gamma_prev, k = s.kollig_keller ? 1 : p_prev;
  double spent = sum_before_prev;
  if (k <= spent) return true;  // 1. the μ budget is spent
  if (prev_delta) return false;  // w_{j−1} = 0 takes nothing
  double a = m_prev * t_prev > 0 ? s.c_clamp / (m_prev * t_prev) : kInfinity;
  if (std::isinf(gamma))  // 2. the earlier segment surely takes everything left
    return std::min(a, s.c_d) / d_max >= 1 - spent;
  if (d_max <= gamma) return k - spent <= std::min(a / d_max, 1.0);  // 3.
  return gamma * (k - spent) <= a;                                   // 4.
}

double VpsWeightState::PrevWeight(double d, const WeightSettings& s) const {
  if (first || prev_delta) return 0;
  return SegmentWeight(sum_before_prev, VplFactor(gamma_prev, d) * p_prev, m_prev, t_prev, d, false, s);
}

PairWeights WeighPair(const VpsWeightState& v, double m, double d, double d_next, double t,
                      bool vpl_on_emitter, bool vpl_delta, const WeightSettings& s) {
  PairWeights p;
  // w_{j−1}: VPS at v_{j−1}, VPL at v_j (an eye vertex, never an emitter).
  p.w_prev = v.PrevWeight(d, s);
  if (vpl_delta || std::isinf(m)) return p;  // no technique ends on a delta vertex
  double sum = v.sum_before_prev + p.w_prev;
  double mu = VplFactor(v.gamma, d_next) * MuFactor(v.gamma, d, m) * v.p_prev;
  p.w = SegmentWeight(sum, mu, m, t, d_next, vpl_on_emitter, s);
  return p;
}

std::vector<double> PathWeights(const std::vector<double>& m, const std::vector<double>& d,
                                const std::vector<bool>& delta, const std::vector<double>& t,
                                bool light_on_emitter, const WeightSettings& s) {
  size_t n = m.size();  // vertices v_1 … v_n; v_n on the light
  std::vector<double> w(n > 0 ? n - 1 : 0);
  double theta = 0, p = 1, sum = 0;
  for (size_t j = 0; j + 1 < n; ++j) {  // segment v_{j+1} → v_{j+2}
    double gamma = Gamma(theta, s);
    double f = MuFactor(gamma, d[j], m[j]);
    bool ends_on_delta = delta[j] || delta[j + 1];
    if (!ends_on_delta) {
      double mu = VplFactor(gamma, d[j + 1]) * f * p;
      w[j] = SegmentWeight(sum, mu, m[j], t[j], d[j + 1], light_on_emitter && j + 2 == n, s);
    }
    sum += w[j];
    p *= f;
    theta += ThetaStep(m[j]);
  }
  return w;
}

}  // namespace bdlc
