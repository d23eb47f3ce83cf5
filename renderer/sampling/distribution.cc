#include "renderer/sampling/distribution.h"

#include <algorithm>
#include <cmath>

namespace bdlc {

Distribution1D::Distribution1D(std::span<const float> weights) {
  size_t n = weights.size();
  pmf_.resize(n);
  cdf_.resize(n + 1);
  cdf_[0] = 0;
  for (size_t i = 0; i < n; ++i) {
    double w = std::isfinite(weights[i]) && weights[i] > 0 ? weights[i] : 0.0;
    cdf_[i + 1] = cdf_[i] + w;
  }
  total_ = cdf_[n];
  if (total_ <= 0) {
    // All-zero weights: fall back to uniform so that sampling stays defined.
    for (size_t i = 0; i <= n; ++i) cdf_[i] = n ? double(i) / n : 0;
  } else {
    for (size_t i = 0; i <= n; ++i) cdf_[i] /= total_;
  }
  cdf_[n] = 1;
  for (size_t i = 0; i < n; ++i) pmf_[i] = float(cdf_[i + 1] - cdf_[i]);
}

size_t Distribution1D::Sample(float u, float* rescaled) const {
  // First bin whose upper CDF edge exceeds u; empty bins are never chosen.
  auto it = std::upper_bound(cdf_.begin() + 1, cdf_.end(), double(u));
  size_t i = std::min<size_t>(it - cdf_.begin() - 1, pmf_.size() - 1);
  while (pmf_[i] == 0 && i + 1 < pmf_.size()) ++i;
  if (rescaled) {
    double width = cdf_[i + 1] - cdf_[i];
    float r = width > 0 ? float((u - cdf_[i]) / width) : 0.f;
    *rescaled = std::clamp(r, 0.f, 0x1.fffffep-1f);
  }
  return i;
}

float Distribution1D::SampleContinuous(float u, float* pdf, size_t* index) const {
  float r;
  size_t i = Sample(u, &r);
  if (pdf) *pdf = pmf_[i] * float(pmf_.size());
  if (index) *index = i;
  return std::min((float(i) + r) / float(pmf_.size()), 0x1.fffffep-1f);
}

Distribution2D::Distribution2D(std::span<const float> weights, int width, int height)
    : width_(width), height_(height) {
  std::vector<float> row_sums(height);
  conditional_.reserve(height);
  for (int y = 0; y < height; ++y) {
    auto row = weights.subspan(size_t(y) * width, width);
    conditional_.emplace_back(row);
    row_sums[y] = float(conditional_.back().total());
  }
  marginal_ = Distribution1D(row_sums);
}

Vec2 Distribution2D::Sample(Vec2 u, float* pdf) const {
  float pdf_v, pdf_u;
  size_t row;
  float v = marginal_.SampleContinuous(u.y, &pdf_v, &row);
  float x = conditional_[row].SampleContinuous(u.x, &pdf_u);
  *pdf = pdf_u * pdf_v;
  return {x, v};
}

float Distribution2D::Pdf(Vec2 uv) const {
  int x = std::clamp(int(uv.x * width_), 0, width_ - 1);
  int y = std::clamp(int(uv.y * height_), 0, height_ - 1);
  return marginal_.Pmf(y) * height_ * conditional_[y].Pmf(x) * width_;
}

}  // namespace bdlc
