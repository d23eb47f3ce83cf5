#include "renderer/textures/bitmap_texture.h"

#include <array>
#include <cmath>

#include "renderer/core/error.h"
#include "renderer/image/srgb.h"

namespace bdlc {
float UvTransform::Stretch() const { return std::sqrt(std::abs(a * d - b * c)); }

Image DecodeBitmap(const BitmapFile& file, const BitmapDecoding& how, const std::string& file_name) {
  bool has_alpha = file.channels == 2 || file.channels == 4;
  if (how.channel == 3 && !has_alpha)
    ThrowInputError(file_name, "has no alpha channel ({} channels)", file.channels);
  if (how.channel < -1 || how.channel > 3) ThrowInputError(file_name, "no channel {}", how.channel);
  float gamma = how.gamma == 0 ? (file.linear ? 1.f : -1.f) : how.gamma;
  // 8-bit values are k/255: one table decodes them all.
  std::array<float, 256> table{};
  bool tabled = file.bits == 8 && gamma != 1;
  for (int k = 0; tabled && k < 256; ++k)
    table[size_t(k)] = gamma < 0 ? SrgbToLinear(float(k) / 255.f) : std::pow(float(k) / 255.f, gamma);
  auto decode = [&](float v) {
    if (gamma == 1) return v;
    if (tabled) return table[size_t(std::lround(v * 255.f))];
    return gamma < 0 ? SrgbToLinear(v) : std::pow(std::max(v, 0.f), gamma);
  };
  Image out(file.width, file.height);
  int grey = file.channels <= 2;
  for (int y = 0; y < file.height; ++y)
    for (int x = 0; x < file.width; ++x) {
      Color c;
      if (how.channel == 3) {
        c = Color(file.at(x, y, file.channels - 1));
      } else if (how.channel >= 0) {
        c = Color(decode(file.at(x, y, grey ? 0 : how.channel)));
      } else if (grey) {
        c = Color(decode(file.at(x, y, 0)));
      } else {
        c = Color(decode(file.at(x, y, 0)), decode(file.at(x, y, 1)), decode(file.at(x, y, 2)));
      }
      if (!(c.r >= 0 && c.g >= 0 && c.b >= 0))
        ThrowInputError(file_name, "texel ({}, {}) is negative: a texture holds reflectances", x, y);
      out.at(x, y) = c;
    }
  return out;
}

}  // namespace bdlc
