// Discrete and piecewise-constant distributions built from non-negative weights.
#pragma once

#include <span>
#include <vector>

#include "renderer/core/vec.h"

namespace bdlc {

// Picks index i with probability w_i / sum(w). Sampling by binary search on the CDF.
class Distribution1D {
 public:
  Distribution1D() = default;
  explicit Distribution1D(std::span<const float> weights);

  size_t size() const { return pmf_.size(); }
  bool empty() const { return pmf_.empty(); }
  double total() const { return total_; }
  float Pmf(size_t i) const { return pmf_[i]; }

  // Returns an index with probability Pmf(index); `u` is rescaled to [0, 1)
  // within the chosen bin so that it can be reused.
  size_t Sample(float u, float* rescaled = nullptr) const;
  // Continuous sample in [0, 1) over the piecewise-constant density of the
  // weights; `pdf` is the density with respect to [0, 1).
  float SampleContinuous(float u, float* pdf, size_t* index = nullptr) const;

 private:
  std::vector<float> pmf_;
  std::vector<double> cdf_;  // size()+1 entries, cdf_[0] = 0, cdf_.back() = 1
  double total_ = 0;
};

// Piecewise-constant density on [0,1]^2 from a row-major grid of weights
// (rows = v). Used for environment-map importance sampling.
class Distribution2D {
 public:
  Distribution2D() = default;
  Distribution2D(std::span<const float> weights, int width, int height);

  // Returns (u, v) in [0,1)^2 and the density with respect to [0,1]^2.
  Vec2 Sample(Vec2 u, float* pdf) const;
  float Pdf(Vec2 uv) const;

 private:
  int width_ = 0, height_ = 0;
  std::vector<Distribution1D> conditional_;  // one per row
  Distribution1D marginal_;                  // over rows
};

}  // namespace bdlc
