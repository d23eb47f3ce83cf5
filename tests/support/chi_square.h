// Chi-square goodness-of-fit of a direction sampler against its density.
//
// Directions are binned in (t, φ) around a lobe axis, t mapping the angle θ
// from the axis by θ = s (exp(λt) - 1): linear within a lobe of angular
// width s, logarithmic beyond. This keeps the test powerful for
// very sharp lobes (Phong n = 1e4, GGX α = 0.001), where a plain θ/φ grid
// would put all samples into one bin. Expected counts integrate the pdf over
// each bin numerically in the mapped domain. Samples that fail go to an
// extra bin whose expected count is N (1 - ∫pdf).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "renderer/core/vec.h"

namespace bdlc::test {

struct ChiSquareResult {
  double statistic = 0;
  int dof = 0;
  double p_value = 1;
  double pdf_integral = 0;  // ∫ pdf over the sphere, numerically
  double failure_fraction = 0;
  std::string Describe() const;
};

struct ChiSquareConfig {
  Vec3 axis{0, 0, 1};  // lobe centre
  float scale = 1;     // angular width of the lobe, radians
  int t_bins = 40, phi_bins = 40;
  int sub = 8;         // sub-samples per bin edge for the pdf integration
  int samples = 400000;
  double min_expected = 5;  // bins below are pooled
};

// `sample(i, *dir)` returns false when sample i failed; `pdf(dir)` is the
// solid-angle density claimed for the sampler.
ChiSquareResult ChiSquareTest(const ChiSquareConfig& config,
                              const std::function<bool(int, Vec3*)>& sample,
                              const std::function<double(const Vec3&)>& pdf);

// Pearson's χ² of binned counts against their expected counts, bins
// expecting fewer than `min_expected` pooled into one; dof = bins − 1.
ChiSquareResult CountsChiSquare(const std::vector<double>& observed, const std::vector<double>& expected,
                                double min_expected = 5);

// Upper tail of the chi-square distribution (Wilson–Hilferty; accurate for
// the dozens to thousands of degrees of freedom used here).
double ChiSquarePValue(double statistic, int dof);

}  // namespace bdlc::test
