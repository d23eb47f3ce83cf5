#include "tests/support/chi_square.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <vector>

#include <fmt/format.h>

#include "renderer/core/frame.h"

namespace bdlc::test {

std::string ChiSquareResult::Describe() const {
  return fmt::format("chi2 = {:.1f}, dof = {}, p = {:.3g}, integral of pdf = {:.5f}, failed = {:.4f}",
                     statistic, dof, p_value, pdf_integral, failure_fraction);
}

double ChiSquarePValue(double x, int k) {
  if (k <= 0) return 1;
  double z = (std::cbrt(x / k) - (1 - 2.0 / (9 * k))) / std::sqrt(2.0 / (9 * k));
  return 0.5 * std::erfc(z / std::sqrt(2.0));
}

ChiSquareResult CountsChiSquare(const std::vector<double>& observed, const std::vector<double>& expected,
                                double min_expected) {
  ChiSquareResult r;
  double pooled_obs = 0, pooled_exp = 0;
  int bins = 0;
  for (size_t b = 0; b < observed.size(); ++b) {
    if (expected[b] < min_expected) {
      pooled_obs += observed[b], pooled_exp += expected[b];
      continue;
    }
    r.statistic += (observed[b] - expected[b]) * (observed[b] - expected[b]) / expected[b];
    ++bins;
  }
  if (pooled_exp >= min_expected) {
    r.statistic += (pooled_obs - pooled_exp) * (pooled_obs - pooled_exp) / pooled_exp;
    ++bins;
  }
  r.dof = bins - 1;
  r.p_value = ChiSquarePValue(r.statistic, r.dof);
  return r;
}

ChiSquareResult ChiSquareTest(const ChiSquareConfig& c,
                              const std::function<bool(int, Vec3*)>& sample,
                              const std::function<double(const Vec3&)>& pdf) {
  Frame frame = Frame::FromNormal(Normalize(c.axis));
  // θ(t) = s (exp(λt) - 1), θ(1) = π: linear near the axis with resolution
  // ~s λ / t_bins, logarithmic further out, so that both the lobe and long
  // tails (GGX falls off as θ^-4) get bins over which the pdf is smooth.
  double s = c.scale;
  double lambda = std::log1p(M_PI / s);
  auto theta_to_t = [&](double theta) { return std::log1p(theta / s) / lambda; };
  auto t_to_theta = [&](double t, double* dtheta_dt) {
    double e = std::exp(lambda * t);
    *dtheta_dt = s * lambda * e;
    return s * (e - 1);
  };
  auto to_bin = [&](const Vec3& w) {
    Vec3 l = frame.ToLocal(w);
    // atan2 keeps precision near the axis, where acos of a float rounds
    // angles below ~3e-4 rad to zero.
    double theta = std::atan2(std::hypot(double(l.x), double(l.y)), double(l.z));
    double phi = std::atan2(l.y, l.x);
    if (phi < 0) phi += 2 * M_PI;
    int ti = std::min(int(theta_to_t(theta) * c.t_bins), c.t_bins - 1);
    int pi = std::min(int(phi / (2 * M_PI) * c.phi_bins), c.phi_bins - 1);
    return ti * c.phi_bins + pi;
  };
  int nbins = c.t_bins * c.phi_bins;
  std::vector<double> observed(nbins + 1, 0), expected(nbins + 1, 0);
  int failures = 0;
  for (int i = 0; i < c.samples; ++i) {
    Vec3 w;
    if (!sample(i, &w)) {
      ++failures;
      continue;
    }
    observed[to_bin(w)] += 1;
  }
  // Integrate the pdf in (t, φ): dω = sinθ (dθ/dt) dt dφ, midpoint rule.
  double integral = 0;
  int sub_t = 2 * c.sub, sub_phi = c.sub;
  for (int ti = 0; ti < c.t_bins; ++ti) {
    for (int pi = 0; pi < c.phi_bins; ++pi) {
      double sum = 0;
      for (int a = 0; a < sub_t; ++a) {
        double t = (ti + (a + 0.5) / sub_t) / c.t_bins;
        double dtheta_dt;
        double theta = t_to_theta(t, &dtheta_dt);
        double st = std::sin(theta), ct = std::cos(theta);
        for (int b = 0; b < sub_phi; ++b) {
          double phi = (pi + (b + 0.5) / sub_phi) / c.phi_bins * 2 * M_PI;
          Vec3 local(float(st * std::cos(phi)), float(st * std::sin(phi)), float(ct));
          sum += pdf(frame.ToWorld(local)) * st * dtheta_dt;
        }
      }
      double area = (1.0 / c.t_bins) * (2 * M_PI / c.phi_bins) / (sub_t * sub_phi);
      expected[ti * c.phi_bins + pi] = sum * area;
      integral += sum * area;
    }
  }
  ChiSquareResult r;
  r.pdf_integral = integral;
  if (std::getenv("BDLC_CHI2_VERBOSE")) {
    // The bins that disagree most, for debugging a sampler.
    std::vector<int> idx(nbins);
    std::iota(idx.begin(), idx.end(), 0);
    auto z = [&](int i) {
      double e = expected[i] * c.samples;
      return (observed[i] - e) / std::sqrt(std::max(e, 1.0));
    };
    std::sort(idx.begin(), idx.end(), [&](int a, int b) { return std::abs(z(a)) > std::abs(z(b)); });
    for (int k = 0; k < 12; ++k)
      fmt::print(stderr, "bin t={} phi={}: observed {} expected {:.1f} (z {:.1f})\n",
                 idx[k] / c.phi_bins, idx[k] % c.phi_bins, observed[idx[k]],
                 expected[idx[k]] * c.samples, z(idx[k]));
  }
  r.failure_fraction = double(failures) / c.samples;
  for (int i = 0; i < nbins; ++i) expected[i] *= c.samples;
  observed[nbins] = failures;
  expected[nbins] = std::max(0.0, 1 - integral) * c.samples;
  // Pool small bins (in order of expected count) until each pool is large enough.
  std::vector<int> order(nbins + 1);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return expected[a] < expected[b]; });
  double pool_obs = 0, pool_exp = 0;
  int cells = 0;
  for (int idx : order) {
    double e = expected[idx], o = observed[idx];
    if (e < c.min_expected) {
      pool_obs += o;
      pool_exp += e;
      if (pool_exp >= c.min_expected) {
        r.statistic += (pool_obs - pool_exp) * (pool_obs - pool_exp) / pool_exp;
        ++cells;
        pool_obs = pool_exp = 0;
      }
      continue;
    }
    r.statistic += (o - e) * (o - e) / e;
    ++cells;
  }
  if (pool_exp > 0) {
    r.statistic += (pool_obs - pool_exp) * (pool_obs - pool_exp) / std::max(pool_exp, 1e-3);
    ++cells;
  } else if (pool_obs > 0) {
    // Samples where the density claims (almost) nothing: a clear mismatch.
    r.statistic += pool_obs * 1e6;
    ++cells;
  }
  r.dof = std::max(cells - 1, 1);
  r.p_value = ChiSquarePValue(r.statistic, r.dof);
  return r;
}

}  // namespace bdlc::test
