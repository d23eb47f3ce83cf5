// The weights of ALGORITHM.md §4: its golden values (each recomputed by
// hand before use), and its properties on 10^6 random paths — through each
// technique's own code path (a VPS's stored state and one pair), checked
// against the one-loop reference.
#include "renderer/vpl/bidir_weights.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace bdlc {
namespace {

constexpr double kInf = kInfinity;

// The techniques' weights of a path, each from its VPS's own state.
std::vector<double> TechniqueWeights(const std::vector<double>& m, const std::vector<double>& d,
                                     const std::vector<bool>& delta, const std::vector<double>& t,
                                     VplRole light, const WeightSettings& s) {
  size_t n = m.size();
  std::vector<double> w(n - 1);
  VpsWeightState vps;
  for (size_t j = 0; j + 1 < n; ++j) {
    bool last = j + 2 == n;
    PairWeights p = WeighPair(vps, m[j], d[j], d[j + 1], t[j], last ? light : VplRole::kScattering,
                              delta[j + 1], s);
    if (!delta[j]) w[j] = p.w;
    if (j > 0) EXPECT_NEAR(p.w_prev, w[j - 1], 1e-12) << "the VPS recomputes its predecessor's weight";
    vps = vps.Next(m[j], d[j], t[j], delta[j], j > 0 ? w[j - 1] : 0, s);
  }
  return w;
}

struct Golden {
  const char* name;
  std::vector<double> m, d;
  std::vector<bool> delta;
  std::vector<double> t;
  double c_clamp;
  std::vector<double> w;
};

TEST(BidirWeights, GoldenValuesOfTheAlgorithm) {
  // C_D = C_μ = 1, C_M = 100, emitter D = 0.3 (the last vertex).
  const Golden cases[] = {
      {"A lambert, sharp gloss, light", {0.3, 300, 0}, {0.3, 300, 0.3}, {false, false, false}, {4, 0.25}, 1,
       {1.0 / 360, 1.0 / 300 - 1.0 / 360}},
      {"B sharp gloss, lambert, light", {300, 0.3, 0}, {300, 0.3, 0.3}, {false, false, false}, {4, 0.25}, 1,
       {1.0 / 360, 1 - 1.0 / 360}},
      {"E gloss, lambert, lambert, light", {300, 0.3, 0.3, 0}, {300, 0.3, 0.3, 0.3}, {false, false, false, false},
       {4, 400, 0.25}, 1, {1.0 / 360, 1.0 / 36, 1 - 1.0 / 360 - 1.0 / 36}},
      {"F lambert, gloss D 100 M 300, light", {0.3, 300, 0}, {0.3, 100, 0.3}, {false, false, false}, {4, 0.25}, 1e6,
       {0.01, 0}},
      {"G mirror, lambert, light", {kInf, 0.3, 0}, {kInf, 0.3, 0.3}, {true, false, false}, {1, 1}, 1e6, {0, 1}},
      // Ours: ALGORITHM.md's table does not pin the square root in Γ's
      // threshold (A-H give the same weights without it); this case does:
      // Θ_2 = 0.0326 lies between 1/(100π) = 0.0032 and sqrt(1/(100π)) = 0.0564.
      {"I sharp gloss, moderate gloss M D 3, light", {300, 3, 0}, {300, 3, 0.3}, {false, false, false}, {4, 0.25}, 1,
       {1.0 / 3600, 1 - 1.0 / 3600}},
      {"H lambert, mirror, lambert, light", {0.3, kInf, 0.3, 0}, {0.3, kInf, 0.3, 0.3}, {false, true, false, false},
       {1, 1, 1}, 1e6, {0, 0, 0}},
  };
  for (const Golden& g : cases) {
    WeightSettings s;
    s.c_clamp = g.c_clamp;
    std::vector<double> ref = PathWeights(g.m, g.d, g.delta, g.t, VplRole::kEmitter, s);
    std::vector<double> tech = TechniqueWeights(g.m, g.d, g.delta, g.t, VplRole::kEmitter, s);
    ASSERT_EQ(ref.size(), g.w.size()) << g.name;
    for (size_t j = 0; j < g.w.size(); ++j) {
      EXPECT_NEAR(ref[j], g.w[j], 1e-9) << g.name << ": w_" << j + 1;
      EXPECT_NEAR(tech[j], g.w[j], 1e-9) << g.name << ": w_" << j + 1 << " through its technique";
    }
  }
}

TEST(BidirWeights, DeltaAndZeroConventions) {
  EXPECT_EQ(ThetaStep(kInf), 0) << "a delta vertex adds nothing to Θ";
  EXPECT_EQ(ThetaStep(0), kInf);
  EXPECT_EQ(MuFactor(kInf, kInf, kInf), 1);
  EXPECT_EQ(MuFactor(1, kInf, kInf), 0);
  EXPECT_EQ(MuFactor(1, 0, 0), 1) << "D = 0 gives the factor 1";
  EXPECT_EQ(VplFactor(kInf, 1e9), 1);
  EXPECT_EQ(Gamma(0, WeightSettings{}), kInf) << "Γ_1 = ∞, so μ_1 = 1";
  WeightSettings s;
  EXPECT_EQ(SegmentWeight(0, 1, 1, 1, kInf, VplRole::kScattering, s), 0) << "a VPL on a delta vertex";
  EXPECT_EQ(SegmentWeight(0, 1, kInf, 1, 1, VplRole::kScattering, s), 0) << "a VPS on a delta vertex";
}

// A random path: lengths 2-8, vertices Lambertian-like, glossy (M, D up to
// 10^4), delta, or with M = 0; random T over eight decades.
struct RandomPath {
  std::vector<double> m, d, t;
  std::vector<bool> delta;
};
RandomPath Draw(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  RandomPath p;
  int n = 2 + int(u(rng) * 7);
  for (int i = 0; i < n; ++i) {
    double kind = u(rng);
    bool delta = i + 1 < n && kind < 0.1;
    double m = delta ? kInf : kind < 0.15 ? 0 : kind < 0.55 ? 0.1 + u(rng) * 0.3 : std::pow(10, u(rng) * 4);
    double d = delta ? kInf : m == 0 ? 0 : m * std::pow(10, u(rng) * 2 - 1);
    p.m.push_back(m), p.d.push_back(d), p.delta.push_back(delta);
    if (i + 1 < n) p.t.push_back(std::pow(10, u(rng) * 8 - 4));
  }
  return p;
}

TEST(BidirWeights, PropertiesHoldOnAMillionRandomPaths) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  int energy_bound = 0, mu_ends = 0;
  for (int k = 0; k < 1000000; ++k) {
    RandomPath p = Draw(rng);
    WeightSettings s;
    s.c_clamp = std::pow(10, u(rng) * 8 - 4);
    VplRole light = VplRole(int(u(rng) * 3));
    std::vector<double> w = TechniqueWeights(p.m, p.d, p.delta, p.t, light, s);
    std::vector<double> ref = PathWeights(p.m, p.d, p.delta, p.t, light, s);
    double sum = 0, theta = 0, mu_prev = 1, gamma_prev = kInf, prod = 1;
    bool ended = false;
    for (size_t j = 0; j < w.size(); ++j) {
      ASSERT_NEAR(w[j], ref[j], 1e-12) << "path " << k << " w_" << j + 1;
      ASSERT_GE(w[j], 0);
      double gamma = Gamma(theta, s);
      ASSERT_LE(gamma, gamma_prev) << "Γ is non-increasing";
      VplRole role = j + 1 == w.size() ? light : VplRole::kScattering;
      double mu = p.delta[j] || p.delta[j + 1]
                      ? -1
                      : VplFactor(gamma, p.d[j + 1], role) * MuFactor(gamma, p.d[j], p.m[j]) * prod;
      if (mu >= 0) {
        ASSERT_LE(mu, mu_prev * (1 + 1e-12)) << "μ is non-increasing";
        mu_prev = mu;
      }
      if (j == 0) ASSERT_TRUE(std::isinf(gamma)) << "Γ_1 = ∞: the first VPS is standard VPL";
      // (to rounding: μ_p ≤ μ_j holds to an ulp, so μ_p − Σ may be 1e-20)
      if (ended) ASSERT_LE(w[j], 1e-12) << "after a binding w^μ every later weight is 0";
      if (w[j] > 0 && mu >= 0) {
        ASSERT_LE(sum + w[j], mu * (1 + 1e-12) + 1e-15) << "Σ_{i≤j} w_i ≤ μ_j";
        if (std::abs(w[j] - (mu - sum)) < 1e-15 && mu < 1) ended = true, ++mu_ends;
      }
      sum += w[j];
      double step = ThetaStep(p.m[j]);
      ASSERT_GE(step, 0) << "Θ is non-decreasing";
      theta += step;
      prod *= MuFactor(gamma, p.d[j], p.m[j]);
      gamma_prev = gamma;
    }
    ASSERT_LE(sum, 1 + 1e-12) << "path " << k;
    energy_bound += sum > 1 - 1e-12;
  }
  RecordProperty("paths_summing_to_one", energy_bound);
  EXPECT_GT(energy_bound, 1000) << "w^E binds on many paths";
  EXPECT_GT(mu_ends, 1000) << "w^μ ends many subpaths";
}

TEST(BidirWeights, TheEmissionTechniqueTakesAtMostWhatTheOthersLeft) {
  // An eye path that reaches the emitter at v_n: the techniques' weights
  // plus the emission weight, from the state the eye path holds there,
  // stay ≤ 1 — and make 1 when the last segment is clamped after sharp
  // gloss (Γ = ∞), so the clamped remainder of a highlight is rendered.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  int took = 0;
  for (int k = 0; k < 300000; ++k) {
    RandomPath p = Draw(rng);
    WeightSettings s;
    s.c_clamp = std::pow(10, u(rng) * 8 - 4);
    s.kollig_keller = u(rng) < 0.2;
    size_t n = p.m.size();
    VpsWeightState vps;
    double sum = 0, w_last = 0;
    for (size_t j = 0; j + 1 < n; ++j) {
      PairWeights pw = WeighPair(vps, p.m[j], p.d[j], p.d[j + 1], p.t[j],
                                 j + 2 == n ? VplRole::kEmitter : VplRole::kScattering, p.delta[j + 1], s);
      double w = p.delta[j] ? 0 : pw.w;
      sum += w;
      vps = vps.Next(p.m[j], p.d[j], p.t[j], p.delta[j], j > 0 ? w_last : 0, s);
      w_last = w;
    }
    double we = vps.EmissionWeight(p.d[n - 1], s);
    ASSERT_GE(we, 0);
    ASSERT_LE(sum + we, 1 + 1e-12) << "path " << k;
    took += we > 1e-3;
  }
  EXPECT_GT(took, 10000);
  // Sharp gloss (M_1 = 300) clamped toward the light: Γ_2 = ∞, the rest is emission's.
  WeightSettings s{.c_clamp = 0.1};
  VpsWeightState v1, v2 = v1.Next(300, 300, 1, false, 0, s);
  double w1 = WeighPair(v1, 300, 300, 0.3, 1, VplRole::kEmitter, false, s).w;
  EXPECT_NEAR(w1, 0.1 / 90, 1e-12);
  EXPECT_NEAR(v2.EmissionWeight(0.3, s), 1 - w1, 1e-12);
  // A Lambertian v_1, unclamped: the emitter VPL takes it all.
  WeightSettings open;
  VpsWeightState d2 = v1.Next(0.3, 0.3, 1, false, 0, open);
  EXPECT_EQ(d2.EmissionWeight(0.3, open), 0);
}

TEST(BidirWeights, DeltaEmittersTakeWhatTheEarlierTechniquesLeft) {
  // A spot light at the end (D = 20): no w^C, no w^D and no VPL factor in
  // μ on its segment, so the last technique takes P_j − Σ however large
  // M T D and D are; an area light's sample in its place is clamped (its
  // remainder is emission's) and limited by Γ / D.
  WeightSettings s{.c_clamp = 0.01};
  // Lambertian, Lambertian, light: w_1 = C / (M T D) = 0.01 / 0.36; Γ_2 = 1,
  // F_2 = 1 (M_2 = D_2 = 0.3), so μ_2 = 1 for the spot, 1/20 for an area light.
  std::vector<double> m{0.3, 0.3, 0}, d{0.3, 0.3, 20}, t{4, 1e4};
  std::vector<bool> delta{false, false, false};
  std::vector<double> w = PathWeights(m, d, delta, t, VplRole::kDeltaEmitter, s);
  std::vector<double> tech = TechniqueWeights(m, d, delta, t, VplRole::kDeltaEmitter, s);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NEAR(w[0], 0.01 / 0.36, 1e-12);
  EXPECT_NEAR(w[1], 1 - 0.01 / 0.36, 1e-12) << "M T D = 6·10^4 ≫ C_clamp, D = 20 ≫ C_D: nothing binds";
  EXPECT_NEAR(tech[1], w[1], 1e-12) << "through its technique";
  std::vector<double> area = PathWeights(m, d, delta, t, VplRole::kEmitter, s);
  EXPECT_NEAR(area[1], 0.01 / 6e4, 1e-15) << "an area light's VPL stays clamped";
  std::vector<double> near_t{4, 1e-3};  // M T D = 0.006 < C_clamp: w^μ binds
  area = PathWeights(m, d, delta, near_t, VplRole::kEmitter, s);
  EXPECT_NEAR(area[1], 1.0 / 20 - area[0], 1e-12) << "and within Γ_2 / D_3";
  // A glossy second vertex (M_2 = D_2 = 5, Γ_2 = 1): F_2 = 1/5 still binds.
  s.c_clamp = kInf;
  std::vector<double> gloss_m{0.3, 5, 0}, gloss_d{0.3, 5, 20};
  w = PathWeights(gloss_m, gloss_d, delta, t, VplRole::kDeltaEmitter, s);
  EXPECT_NEAR(w[0], 0.2, 1e-12) << "w^D of the glossy VPL";
  EXPECT_NEAR(w[1], 0.0, 1e-12) << "μ_2 = P_2 = 1/5, all spent by w_1";
  // The first VPS (standard VPL) takes a delta light's whole pair.
  EXPECT_EQ(WeighPair(VpsWeightState{}, 5, 0.3, 20, 1e6, VplRole::kDeltaEmitter, false, s).w, 1);
}

TEST(BidirWeights, KolligKellerIsBdlcWithMuOne) {
  // ∏(1 − w_i) ≥ 1 − Σ w_i = w^E: the KK constraint never binds, so bdlc-kk's
  // weights are bdlc's with μ ≡ 1.
  std::mt19937_64 rng(3);
  for (int k = 0; k < 100000; ++k) {
    RandomPath p = Draw(rng);
    WeightSettings kk;
    kk.kollig_keller = true;
    kk.c_clamp = 0.5;
    WeightSettings mu_one = kk;
    mu_one.kollig_keller = false;
    mu_one.c_mu = kInf;  // Γ = ∞ at every vertex: μ ≡ 1
    std::vector<double> a = PathWeights(p.m, p.d, p.delta, p.t, VplRole::kEmitter, kk);
    std::vector<double> b = PathWeights(p.m, p.d, p.delta, p.t, VplRole::kEmitter, mu_one);
    for (size_t j = 0; j < a.size(); ++j) {
      double prod = 1;
      for (size_t i = 0; i < j; ++i) prod *= 1 - a[i];
      double sum = 0;
      for (size_t i = 0; i < j; ++i) sum += a[i];
      ASSERT_GE(prod, 1 - sum - 1e-12);
      ASSERT_NEAR(a[j], b[j], 1e-12);
    }
  }
}

TEST(BidirWeights, LengthOneEyePathsAreStandardVpl) {
  // w_1 = min(w^C, w^D) whatever follows: the weight of standard VPL rendering.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 100000; ++k) {
    double m = std::pow(10, u(rng) * 6 - 3), d = std::pow(10, u(rng) * 6 - 3), t = std::pow(10, u(rng) * 6 - 3);
    WeightSettings s;
    s.c_clamp = std::pow(10, u(rng) * 6 - 3);
    VplRole light = VplRole(int(u(rng) * 3));
    double w_c = light == VplRole::kDeltaEmitter ? 1.0 : std::min(s.c_clamp / (m * t * d), 1.0);
    double w_d = light == VplRole::kScattering ? std::min(1 / d, 1.0) : 1.0;
    ASSERT_NEAR(WeighPair(VpsWeightState{}, m, 0.3, d, t, light, false, s).w, std::min(w_c, w_d), 1e-12);
  }
}

TEST(BidirWeights, PruningNeverDropsAPairOfNonZeroWeight) {
  // Random eye-path prefixes up to a VPS at v_j; when Prunable says so,
  // random directions (D_j ≤ d_max, with M_j) and random continuations
  // give weight 0 to every later technique.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  int pruned = 0, tried = 0;
  for (int k = 0; k < 200000; ++k) {
    RandomPath p = Draw(rng);
    if (p.m.size() < 3) continue;
    WeightSettings s;
    s.c_clamp = std::pow(10, u(rng) * 8 - 4);
    s.kollig_keller = u(rng) < 0.2;
    size_t j = 1 + size_t(u(rng) * double(p.m.size() - 2));  // the VPS at v_{j+1} (0-based j)
    VpsWeightState vps;
    std::vector<double> w;
    for (size_t i = 0; i < j; ++i) {
      PairWeights pw = WeighPair(vps, p.m[i], p.d[i], p.d[i + 1], p.t[i], VplRole::kScattering, p.delta[i + 1], s);
      double w_prev = i > 0 ? w[i - 1] : 0;
      w.push_back(p.delta[i] ? 0 : pw.w);
      vps = vps.Next(p.m[i], p.d[i], p.t[i], p.delta[i], w_prev, s);
    }
    // A third of them without a bound on D_j (glossy v_j).
    double d_max = u(rng) < 0.33 ? kInfinity : std::pow(10, u(rng) * 4 - 2);
    ++tried;
    if (!vps.Prunable(d_max, s)) continue;
    ++pruned;
    for (int trial = 0; trial < 20; ++trial) {
      // v_j's own direction: D_j ≤ d_max; then a VPL, or a longer continuation.
      double dj = std::isinf(d_max) ? std::pow(10, u(rng) * 8 - 4) : d_max * u(rng);
      double mj = std::pow(10, u(rng) * 4 - 2);
      double d_next = std::pow(10, u(rng) * 4 - 2), t = std::pow(10, u(rng) * 8 - 4);
      PairWeights pw = WeighPair(vps, mj, dj, d_next, t, VplRole(int(u(rng) * 3)), false, s);
      ASSERT_LE(pw.w, 1e-12) << "path " << k << ": a pruned VPS had weight " << pw.w;
      VpsWeightState next = vps.Next(mj, dj, t, false, pw.w_prev, s);
      PairWeights later = WeighPair(next, 0.3, 0.3, 0.3, 1, VplRole(int(u(rng) * 3)), false, s);
      ASSERT_LE(later.w, 1e-12) << "path " << k << ": a VPS after a pruned one had weight " << later.w;
    }
  }
  RecordProperty("pruned_fraction", std::to_string(double(pruned) / tried));
  EXPECT_GT(pruned, tried / 20) << "pruning that never prunes cannot fail this test";
}

TEST(BidirWeights, ADiffuseUnclampedFirstHitEndsTheEyePathAtOneVps) {
  // ALGORITHM.md §4: case 2 prunes at v_2, exactly standard VPL rendering.
  WeightSettings s;  // no clamp
  VpsWeightState v1;
  double m1 = 0.3, d1 = 0.3, t1 = 2;
  VpsWeightState v2 = v1.Next(m1, d1, t1, false, 0, s);
  EXPECT_TRUE(v2.Prunable(1 / 3.14159265358979, s)) << "Lambertian v_2: D_2 ≤ 1/π";
  // A glossy v_2 (D_2 unbounded) after it: Γ_2 = C_μ bounds what the rest
  // can take by min(1/D_2, 1), which the unclamped w_1 = min(1, C_D/D_2)
  // takes first, whatever D_2.
  EXPECT_TRUE(v2.Prunable(kInfinity, s));
  s.c_clamp = 1e-3;  // clamped: w_1 < 1, the VPS at v_2 may take some
  EXPECT_FALSE(v2.Prunable(1 / 3.14159265358979, s));
  EXPECT_FALSE(v2.Prunable(kInfinity, s));
}

}  // namespace
}  // namespace bdlc
