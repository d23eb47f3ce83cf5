#include "renderer/textures/mip_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bdlc {
namespace {

// Resamples n values (stride `stride` apart) to m ≤ n by area: output i
// covers input [i·n/m, (i+1)·n/m] and is the mean over it, partial input
// texels weighted by their overlap. Exact in the mean.
void AreaResample(const Color* in, size_t stride_in, int n, Color* out, size_t stride_out, int m) {
  double scale = double(n) / m;
  for (int i = 0; i < m; ++i) {
    double a = i * scale, b = (i + 1) * scale;
    Color sum;
    for (int k = int(std::floor(a)); k < n && k < b; ++k) {
      double w = std::min<double>(b, k + 1) - std::max<double>(a, k);
      if (w > 0) sum += in[size_t(k) * stride_in] * float(w);
    }
    out[size_t(i) * stride_out] = sum / float(scale);
  }
}

Image Downsample(const Image& in) {
  int w = std::max(1, in.width / 2), h = std::max(1, in.height / 2);
  Image rows(w, in.height), out(w, h);
  for (int y = 0; y < in.height; ++y) AreaResample(&in.at(0, y), 1, in.width, &rows.at(0, y), 1, w);
  for (int x = 0; x < w; ++x)
    AreaResample(&rows.at(x, 0), size_t(w), in.height, &out.at(x, 0), size_t(w), h);
  return out;
}

// Wraps an integer texel coordinate into [0, n); -1 when it lies outside
// and the mode gives a constant there.
int Wrap(int x, int n, WrapMode mode) {
  if (x >= 0 && x < n) return x;
  switch (mode) {
    case WrapMode::kRepeat:
      return ((x % n) + n) % n;
    case WrapMode::kMirror: {
      int m = ((x % (2 * n)) + 2 * n) % (2 * n);
      return m < n ? m : 2 * n - 1 - m;
    }
    case WrapMode::kClamp:
      return std::clamp(x, 0, n - 1);
    case WrapMode::kZero:
    case WrapMode::kOne:
      return -1;
  }
  return -1;
}

// A texel-space coordinate kept where int arithmetic is safe: far outside
// [0, 1] the float has no fraction left anyway; NaN reads as 0.
float Tame(float v) { return std::isfinite(v) ? std::clamp(v, -1e9f, 1e9f) : 0.f; }
int FloorToInt(float v) { return int(std::floor(v)); }

}  // namespace

MipMap::MipMap(Image image, WrapMode wrap_u, WrapMode wrap_v) : wrap_u_(wrap_u), wrap_v_(wrap_v) {
  if (image.width <= 0 || image.height <= 0 || image.pixels.size() != size_t(image.width) * image.height)
    throw std::invalid_argument("MipMap: an empty or inconsistent image");
  for (const Color& c : image.pixels) max_ = std::max({max_, c.r, c.g, c.b});
  levels_.push_back(std::move(image));
  while (levels_.back().width > 1 || levels_.back().height > 1) levels_.push_back(Downsample(levels_.back()));
}

Color MipMap::Texel(const Image& level, int x, int y) const {
  int wx = Wrap(x, level.width, wrap_u_), wy = Wrap(y, level.height, wrap_v_);
  if (wx < 0) return Color(wrap_u_ == WrapMode::kOne ? 1.f : 0.f);
  if (wy < 0) return Color(wrap_v_ == WrapMode::kOne ? 1.f : 0.f);
  return level.at(wx, wy);
}

Color MipMap::Nearest(Vec2 uv) const {
  const Image& l = levels_[0];
  return Texel(l, FloorToInt(Tame(uv.x * float(l.width))), FloorToInt(Tame(uv.y * float(l.height))));
}

Color MipMap::Bilinear(int level, Vec2 uv) const {
  const Image& l = levels_[size_t(std::clamp(level, 0, levels() - 1))];
  float s = Tame(uv.x * float(l.width) - 0.5f), t = Tame(uv.y * float(l.height) - 0.5f);
  int x = FloorToInt(s), y = FloorToInt(t);
  float fs = s - float(x), ft = t - float(y);
  return (Texel(l, x, y) * (1 - fs) + Texel(l, x + 1, y) * fs) * (1 - ft) +
         (Texel(l, x, y + 1) * (1 - fs) + Texel(l, x + 1, y + 1) * fs) * ft;
}

Color MipMap::Trilinear(Vec2 uv, float width) const {
  const Image& l0 = levels_[0];
  float texels = width * float(std::max(l0.width, l0.height));
  if (!(texels > 1)) return Bilinear(0, uv);  // also NaN: the finest level
  float level = std::min(std::log2(texels), float(levels() - 1));
  int lo = int(level);
  float f = level - float(lo);
  if (lo >= levels() - 1) return Bilinear(levels() - 1, uv);
  return Bilinear(lo, uv) * (1 - f) + Bilinear(lo + 1, uv) * f;
}

Color MipMap::Lookup(TextureFilter filter, Vec2 uv, float width) const {
  switch (filter) {
    case TextureFilter::kNearest:
      return Nearest(uv);
    case TextureFilter::kBilinear:
      return Bilinear(0, uv);
    case TextureFilter::kTrilinear:
      return Trilinear(uv, width);
  }
  return {};
}

}  // namespace bdlc
